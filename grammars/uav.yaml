# ROSGPT's UAV ontology (Koubaa 2023, "UAV JSON Structure"), as data. The wire forms are ROSGPT's:
# `fly` with plain numbers, `hover` with typed values ({"type": "float", "value": ...}), places as
# coordinate tuples ({"type": "tuple", "value": "(latitude, longitude, altitude)"}). The decode
# grammar lets the model copy "(40.71, -74.0, 120)" from the text; convert.py writes ROSGPT's string.
# No takeoff action: ROSGPT's structure has none, and "ascend to 100 meters" is a `fly` up.
name: uav
description: a drone (UAV) that flies, hovers, rotates and lands
max_steps: 8
simulator: uav          # sim/uav.py flies the commands
world: uav_field        # the packaged field: geo origin, geofence, no-fly zones, landing zones

actions:
  - name: navigate_to_point
    description: fly to a point given by coordinates (latitude, longitude[, altitude])
    params:
      - name: coordinates
        type: tuple
        size: [2, 3]
        description: (latitude, longitude) or (latitude, longitude, altitude in meters)

  - name: fly
    description: fly in a direction at a speed, at an altitude, for a time
    params:
      - name: speed
        type: quantity
        dimension: speed
        minimum: 0
        maximum: 30
        default: 5
        description: speed in meters per second
      - name: altitude
        type: quantity
        dimension: length
        minimum: 0
        maximum: 1000
        optional: true
        description: altitude in meters to fly at (or climb to)
      - name: direction
        type: enum
        wire: typed
        values: [north, south, east, west, up, down, forward, backward, left, right]
        words:
          up: [upward, upwards, ascend, climb, higher]
          down: [downward, downwards, descend, lower]
          forward: [ahead, forwards, straight]
          backward: [back, backwards]
        default: forward
        description: the direction to fly in
      - name: duration
        type: quantity
        dimension: time
        minimum: 0
        maximum: 3600
        optional: true
        description: how long to fly, in seconds
      - {name: unit_speed, type: const, value: m/s}
      - {name: unit_altitude, type: const, value: meters}
      - {name: unit_duration, type: const, value: seconds}

  - name: hover
    description: stay in place for a time, at an altitude
    params:
      - name: duration
        type: quantity
        dimension: time
        wire: typed
        minimum: 0
        maximum: 3600
        default: 10
        description: how long to hover, in seconds
      - name: altitude
        type: quantity
        dimension: length
        wire: typed
        minimum: 0
        maximum: 1000
        optional: true
        description: altitude in meters to hover at
      - {name: unit_duration, type: const, value: seconds}
      - {name: unit_altitude, type: const, value: meters}

  - name: rotate
    description: turn in place (yaw) clockwise or counterclockwise
    params:
      - name: angular_velocity
        type: quantity
        dimension: angular_speed
        minimum: 0
        maximum: 180
        default: 30
        extract_as: speed
        description: turning speed in degrees per second
      - name: angle
        type: quantity
        dimension: angle
        minimum: 0
        maximum: 3600
        default: 90
        description: angle to turn in degrees
      - name: is_clockwise
        type: bool
        default: true
        extract_as: direction
        words:
          "true": [clockwise, right]
          "false": [counterclockwise, anticlockwise, left]
        description: true turns clockwise (right), false counterclockwise (left)
      - {name: unit, type: const, value: degrees}

  - name: land
    description: land, at coordinates (latitude, longitude) when given
    params:
      - name: location
        type: tuple
        size: [2]
        optional: true
        description: (latitude, longitude) to land at; null lands where the drone is

examples:
  - text: "Rise to 40 meters"
    steps:
      - {action: fly, speed: null, altitude: "40 meters", direction: up, duration: null}
  - text: "Climb upward at 3 m/s for 8 seconds"
    steps:
      - {action: fly, speed: "3 m/s", altitude: null, direction: up, duration: "8 seconds"}
  - text: "Stay still for half a minute"
    steps:
      - {action: hover, duration: "half a minute", altitude: null}
  - text: "Head to the point (12.5, 45.25, 60)"
    steps:
      - {action: navigate_to_point, coordinates: "(12.5, 45.25, 60)"}
  - text: "Yaw left by 30 degrees, then set down"
    steps:
      - {action: rotate, speed: null, angle: "30 degrees", direction: left}
      - {action: land, location: null}
  - text: "Take a photo of the roof"
    steps: []
