urdf: [1, 2]
model_name: {a: b}
outputs: 7
