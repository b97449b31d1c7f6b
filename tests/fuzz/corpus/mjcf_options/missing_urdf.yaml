urdf: /nonexistent.urdf
model_name: m
outputs: [{file: a.xml}]
