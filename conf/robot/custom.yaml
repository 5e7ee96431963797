# Your robot: an MJCF or URDF plus a small YAML of the keys in conf/robot/go1.yaml (docs/robots.md).
#   train robot=custom robot.mjcf=/path/to/robot.urdf robot.mapping=/path/to/robot.yaml
name: custom
mjcf: ???
mapping: ???
