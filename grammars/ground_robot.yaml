# ROSGPT's ground-robot ontology (Koubaa 2023), as data. `rosgpt-local compile grammars/ground_robot.yaml`
# regenerates ground_robot.schema.json (the wire format) and ground_robot.decode.schema.json (the
# grammar the model is constrained to). See README "Ontology files" for every key.
name: ground_robot
description: a wheeled ground robot that moves, rotates and drives to named places
world: default            # "default" = the house shipped with the package, or a path relative to this file
max_steps: 8

actions:
  - name: move
    description: drive straight forward or backward, by a distance or for a time
    one_of: [distance, duration]      # neither given -> distance takes its default
    rate: {target: linear_speed, numerator: distance, denominator: duration}   # both given -> speed = d / t
    params:
      - name: is_forward
        type: bool
        default: true
        extract_as: direction
        words:
          "true": [forward, forwards, ahead, straight, front]
          "false": [backward, backwards, back, reverse]
        description: true drives forward, false backward
      - name: distance
        type: quantity
        dimension: length
        minimum: 0
        maximum: 1000
        default: 1.0
        description: distance to travel in meters
      - name: duration
        type: quantity
        dimension: time
        minimum: 0
        maximum: 600
        optional: true
        description: drive for this many seconds instead of (or besides) a distance
      - name: linear_speed
        type: quantity
        dimension: speed
        minimum: 0.01
        maximum: 10
        default: 0.5
        extract_as: speed
        description: speed in meters per second, never negative (direction is is_forward)
      - name: unit
        type: const
        value: meter

  - name: rotate
    description: turn in place clockwise or counterclockwise, by an angle or for a time
    one_of: [angle, duration]
    rate: {target: angular_velocity, numerator: angle, denominator: duration}
    params:
      - name: is_clockwise
        type: bool
        default: false
        extract_as: direction
        words:
          "true": [clockwise, right]
          "false": [counterclockwise, anticlockwise, left]
        description: true turns clockwise (right), false counterclockwise (left)
      - name: angle
        type: quantity
        dimension: angle
        minimum: 0
        maximum: 3600
        default: 90
        description: angle to turn in degrees
      - name: duration
        type: quantity
        dimension: time
        minimum: 0
        maximum: 600
        optional: true
        description: turn for this many seconds instead of (or besides) an angle
      - name: angular_velocity
        type: quantity
        dimension: angular_speed
        minimum: 0.1
        maximum: 360
        default: 30
        extract_as: speed
        description: turning speed in degrees per second, never negative
      - name: unit
        type: const
        value: degrees

  - name: go_to_goal
    description: drive to a named place of the house, avoiding walls
    params:
      - name: location
        type: place
        extract_as: place
        description: one of the known places

# Few-shot examples, written in the decoding format (what the model writes). They are validated
# against the compiled grammar when the ontology loads, and are never scored (benchmarks/README).
examples:
  - text: "Go to the office"
    steps:
      - {action: go_to_goal, place: office}
  - text: "Move forward 3 meters"
    steps:
      - {action: move, direction: forward, distance: "3 meters", duration: null, speed: null}
  - text: "turn right"
    steps:
      - {action: rotate, direction: right, angle: null, duration: null, speed: null}
  - text: "take a photo"
    steps: []
  - text: "Spin counterclockwise 45 degrees at 10 degrees per second"
    steps:
      - {action: rotate, direction: counterclockwise, angle: "45 degrees", duration: null, speed: "10 degrees per second"}
  - text: "please drive back to the dock"
    steps:
      - {action: go_to_goal, place: dock}
  - text: "Back up for 4 seconds at 0.2 m/s"
    steps:
      - {action: move, direction: backward, distance: null, duration: "4 seconds", speed: "0.2 m/s"}
  - text: "What is the weather today?"
    steps: []
  - text: "rotate left for three seconds"
    steps:
      - {action: rotate, direction: left, angle: null, duration: "three seconds", speed: null}
  - text: "head to the bedroom"
    steps:
      - {action: go_to_goal, place: bedroom}
