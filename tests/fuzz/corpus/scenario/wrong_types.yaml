name: x
scene: icub_mjcf/scene.xml
duration: 1
noise: {ft: {force_sigma: [1, 2]}}
controllers: 3
