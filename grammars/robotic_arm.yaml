# ROSGPT's robotic-arm ontology (Koubaa 2023, "Robotic Arm JSON Structure"), as data. Every value
# is typed on the wire as ROSGPT's structure writes it ({"type": "float" | "str", "value": ...});
# lengths are in centimeters on the wire (`unit: centimeters`), as its unit_length says.
name: robotic_arm
description: a robotic arm with a gripper
max_steps: 8
simulator: robotic_arm  # sim/arm.py runs the commands
world: arm_cell         # the packaged work cell: the arm's base, the object, a crate

actions:
  - name: move_joint
    description: turn one joint by an angle, in a direction, at a speed
    params:
      - name: joint_name
        type: enum
        wire: typed
        values: [base, shoulder, elbow, wrist, gripper]
        words:
          base: [waist]
          wrist: [hand]
        description: the joint to move
      - name: angle
        type: quantity
        dimension: angle
        wire: typed
        minimum: 0
        maximum: 360
        default: 10
        description: angle to turn the joint by, in degrees
      - name: direction
        type: enum
        wire: typed
        values: [clockwise, counterclockwise, up, down]
        words:
          clockwise: [right]
          counterclockwise: [left, anticlockwise]
          up: [upward, upwards, raise]
          down: [downward, downwards, lower]
        default: clockwise
        description: the direction to turn it
      - name: speed
        type: quantity
        dimension: angular_speed
        wire: typed
        minimum: 0
        maximum: 180
        default: 10
        description: joint speed in degrees per second
      - {name: unit, type: const, value: degrees}
      - {name: unit_speed, type: const, value: degrees/s}

  - name: extend_arm
    description: extend (or retract) the arm by a length, at a speed
    params:
      - name: extension_length
        type: quantity
        dimension: length
        unit: centimeters
        wire: typed
        minimum: 0
        maximum: 100
        default: 5
        extract_as: length
        description: how far to extend, in centimeters
      - name: speed
        type: quantity
        dimension: speed
        unit: cm/s
        wire: typed
        minimum: 0
        maximum: 50
        default: 1
        description: extension speed in centimeters per second
      - {name: unit_length, type: const, value: centimeters}
      - {name: unit_speed, type: const, value: cm/s}

  - name: grip_object
    description: close the gripper on the object with a force, for a time
    params:
      - name: force
        type: quantity
        dimension: force
        wire: typed
        minimum: 0
        maximum: 100
        default: 5
        description: grip force in newtons
      - name: duration
        type: quantity
        dimension: time
        wire: typed
        minimum: 0
        maximum: 600
        default: 2
        description: how long to close the gripper, in seconds
      - {name: unit_force, type: const, value: newtons}
      - {name: unit_duration, type: const, value: seconds}

  - name: release_grip
    description: open the gripper and let go of the object
    params: []

  - name: set_orientation
    description: turn the end effector to an orientation
    params:
      - name: orientation
        type: enum
        wire: typed
        values: [upright, horizontal, downward, inverted]
        words:
          upright: [vertical, up, upwards]
          downward: [down, facing down]
          inverted: [upside down]
        description: the orientation to take

examples:
  - text: "Turn the elbow up by 20 degrees at 5 degrees per second"
    steps:
      - {action: move_joint, joint_name: elbow, angle: "20 degrees", direction: up, speed: "5 degrees per second"}
  - text: "Reach out 12 cm, then close the gripper with 8 newtons"
    steps:
      - {action: extend_arm, length: "12 cm", speed: null}
      - {action: grip_object, force: "8 newtons", duration: null}
  - text: "Let go of it and point the tool straight down"
    steps:
      - {action: release_grip}
      - {action: set_orientation, orientation: downward}
  - text: "What time is it?"
    steps: []
