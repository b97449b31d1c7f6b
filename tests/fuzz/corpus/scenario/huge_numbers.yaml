name: x
scene: icub_mjcf/scene.xml
duration: 1e400
