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
    phrasing:
      say: ["fly to {coordinates}", "navigate to {coordinates}", "go to the point {coordinates}",
            "head to the coordinates {coordinates}", "proceed to {coordinates}", "fly to the waypoint {coordinates}",
            "navigate to the location {coordinates}", "travel to coordinates {coordinates}",
            "move to the position {coordinates}", "reach the point {coordinates}", "make your way to {coordinates}",
            "set course for {coordinates}", "fly over to the point at {coordinates}"]

  - name: fly
    description: fly in a direction, at a speed and an altitude, for a time or a distance
    # ROSGPT's fly has no distance: "fly 1 mile at 40 mph" is 40 mph for 90 s. The model copies the
    # distance (decode-only, wire: none) and convert.py divides: duration = distance / speed, at
    # the default speed when none is said.
    rate: {target: duration, numerator: distance, denominator: speed}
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
      - name: distance
        type: quantity
        dimension: length
        minimum: 0
        wire: none
        description: how far to fly, in meters (becomes the duration at the speed)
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
    phrasing:
      say:
        - "fly {direction:north|south|east|west|forward|backward|left|right}[ at {speed}] for {duration}"
        - "fly {direction:north|south|east|west|forward|backward|left|right} for {duration}[ at {speed}]"
        - "head {direction:north|south|east|west} for {duration}[ at {speed}]"
        - "fly {direction:north|south|east|west|forward|backward|left|right}[ at {speed}]"
        - "move {direction:forward|backward|left|right} for {duration}"
        - "travel {direction:north|south|east|west} at a speed of {speed}[ for {duration}]"
        - "cruise {direction:north|south|east|west|forward}[ at {speed}] for {duration}"
        - "fly {direction:north|south|east|west|forward} at an altitude of {altitude}[ at {speed}][ for {duration}]"
        - "fly {direction:north|south|east|west|forward|backward|left|right} at {speed}[ for {duration}]"
        - "keep an altitude of {altitude} and fly {direction:north|south|east|west|forward} for {duration}"
        - "fly at {speed} {direction:north|south|east|west|forward|backward}[ for {duration}]"
        - "go {direction:north|south|east|west|forward|backward|left|right} for {duration}"
        - "drift {direction:left|right} for {duration}"
        - "fly for {duration}[ at {speed}]"
        - "fly at {speed} for {duration}"
        - "keep flying for {duration}"
        - "ascend to {altitude}{direction=up}[ at {speed}]"
        - "climb to {altitude}{direction=up}"
        - "rise to an altitude of {altitude}{direction=up}"
        - "go up to {altitude}{direction=up}[ at {speed}]"
        - "ascend to an altitude of {altitude}{direction=up}[ at a rate of {speed}]"
        - "climb to a height of {altitude}{direction=up}"
        - "increase your altitude to {altitude}{direction=up}"
        - "gain altitude until you reach {altitude}{direction=up}"
        - "take off and climb to {altitude}{direction=up}"
        - "perform a vertical climb to {altitude}{direction=up}[ at {speed}]"
        - "descend to {altitude}{direction=down}[ at {speed}]"
        - "descend to an altitude of {altitude}{direction=down}"
        - "lower your altitude to {altitude}{direction=down}"
        - "drop to {altitude}{direction=down}"
        - "come down to {altitude}{direction=down}[ at {speed}]"
        - "reduce your altitude to {altitude}{direction=down}"
        - "climb[ at {speed}] for {duration}{direction=up}"
        - "ascend for {duration}{direction=up}[ at {speed}]"
        - "go up for {duration}{direction=up}"
        - "descend[ at {speed}] for {duration}{direction=down}"
        - "go down for {duration}{direction=down}"
        - "fly {direction:up|down} for {duration}[ at {speed}]"
        - "fly {direction:up|down} to {altitude}"
        - "ascend at {speed} until you reach {altitude}{direction=up}"
        - "keep climbing at {speed} till you get to {altitude}{direction=up}"
        - "fly {direction:north|south|east|west|forward|backward|left|right} {distance}[ at {speed}]"
        - "fly {direction:north|south|east|west|forward|backward|left|right} for {distance}[ at {speed}]"
        - "fly {direction:north|south|east|west|forward|backward} a total of {distance}[ at {speed}]"
        - "fly {distance} {direction:north|south|east|west|forward|backward|left|right}[ at {speed}]"
        - "travel {direction:north|south|east|west|forward} for {distance}[ going {speed}]"
        - "cover {distance} {direction:north|south|east|west|forward}[ at {speed}]"
        - "cover {distance} heading {direction:north|south|east|west|forward}[ at {speed}]"
        - "go {direction:north|south|east|west|forward|backward|left|right} {distance}"
        - "move {direction:forward|backward|left|right} {distance}[ at {speed}]"
        - "head {direction:north|south|east|west} for {distance}[ at {speed}]"
        - "fly[ at {speed}] for {distance}"
        - "fly {direction:forward} at {speed} until you have covered {distance}"
        - "proceed {direction:forward} for {distance}[, holding {speed}]"
      words:
        direction:
          forward: [straight ahead, forwards]
          backward: [backwards, in reverse]
          left: [to the left, sideways to the left]
          right: [to the right, sideways to the right]
          north: [northward, due north, to the north]
          south: [southward, due south, to the south]
          east: [eastward, due east, to the east]
          west: [westward, due west, to the west]
          up: [upward, straight up]
          down: [downward, straight down]
      quantity:
        speed: {typical: [1, 25]}
        altitude: {typical: [5, 500]}
        duration: {typical: [2, 900]}
        distance: {typical: [20, 5000]}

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
    phrasing:
      say:
        - "hover for {duration}"
        - "hover in place for {duration}"
        - "hold your position for {duration}"
        - "stay in the air for {duration}"
        - "hover[ at {altitude}] for {duration}"
        - "hover at {altitude}"
        - "hover at an altitude of {altitude}[ for {duration}]"
        - "maintain your position for {duration}"
        - "stay where you are for {duration}"
        - "remain stationary for {duration}"
        - "hover"
        - "hold position"
        - "hover in place"
        - "keep hovering at {altitude} for {duration}"
        - "stay suspended in one spot for {duration}"
        - "wait in the air for {duration}"
        - "then wait up there for {duration}"
        - "park there for {duration}"
        - "stay put for {duration}"
        - "hang there for {duration}"
        - "keep still at that height for {duration}"
        - "don't move for {duration}"
        - "idle aloft for {duration}"
      quantity:
        duration: {typical: [2, 1800]}
        altitude: {typical: [5, 400]}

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
    phrasing:
      say:
        - "rotate {is_clockwise} by {angle}[ at {angular_velocity}]"
        - "rotate {is_clockwise} by {angle} at an angular speed of {angular_velocity}"
        - "turn {is_clockwise} {angle}"
        - "yaw {is_clockwise} by {angle}[ at {angular_velocity}]"
        - "rotate {angle} {is_clockwise}[ at {angular_velocity}]"
        - "turn {is_clockwise}"
        - "spin {is_clockwise} {angle}"
        - "turn {is_clockwise} by {angle} with an angular velocity of {angular_velocity}"
        - "make a {angle} turn {is_clockwise}"
        - "rotate by {angle}"
        - "yaw {is_clockwise}"
        - "turn to the {is_clockwise:true|false}"
      words:
        is_clockwise:
          "true": [to the right, in a clockwise direction]
          "false": [to the left, in a counterclockwise direction, counter-clockwise]
      quantity:
        angle: {typical: [10, 360]}
        angular_velocity: {typical: [5, 90]}

  - name: land
    description: land, at coordinates (latitude, longitude) when given
    params:
      - name: location
        type: tuple
        size: [2]
        optional: true
        description: (latitude, longitude) to land at; null lands where the drone is
    phrasing:
      say: ["land", "land now", "touch down", "set down", "land at the landing zone", "land at {location}",
            "touch down at {location}", "land at the point {location}", "come down and land", "land safely",
            "land on the landing pad", "make a landing", "land at coordinates {location}",
            "return to the ground", "perform a landing"]

# Sentence-level phrasing for the training-data generator (docs/ontology.md).
phrasing:
  prefix: ["please ", "drone, ", "hey drone, ", "could you ", "I want you to ", "now ", "okay, ", "kindly "]
  suffix: [" please", " now", ", thanks", " right away"]
  joiners: [", then ", " and then ", " and ", ", ", ". Then ", ". After that, ", "; ", ", next "]
  first: ["first ", "first, "]
  last: [", finally ", ". Finally, ", " and finally "]
  after: ["after you {a}, {b}", "once you {a}, {b}", "{a} before you {b}", "after {a_ing}, {b}"]
  outside:  # {n}, {length}, {speed}, {time}: drawn anew per sample (training/data.py)
    - take aerial photographs
    - capture a video of the area
    - drop the payload
    - fly in a circle
    - perform a barrel roll
    - do a loop
    - scan the area for people
    - follow the red car
    - fly in a zigzag pattern
    - inspect the bridge
    - spray the field
    - count the cows
    - turn on your camera
    - flash your lights
    - deliver the package
    - start recording
    - search for survivors
    - map the area
    - loop the loop for {time}
    - do barrel rolls for {time}
    - fly in circles for {time}
    - trace an 8 shape in the sky for 30 seconds
    - do aerobatic tricks for a minute
    - weave left and right for {time}
    - circle the building twice
    - orbit the tower at {length}
    - take a photo every {time}
    - record video for {time}
    - drop a marker every {length}
    - film the river for {time} at {speed}
  nothing:
    - how high can you fly?
    - what is your battery level?
    - good morning
    - is it windy today?
    - nice flight
    - where are you?
    - can you hear me?
    - thanks, that was great
  # How people really talk (training/phenomena.py rewrites samples with these).
  repeat: ["{n} times", "{n} times in a row", "{n} times over", "and do it {n} times", "{n} times please"]
  again: [", and do that again", ". Do it again", ", then repeat that", ", and once more", ". Repeat it",
          ", then do the same again", " and then one more time"]
  correction: ["no wait, ", "actually, ", "I mean ", "sorry, ", "scratch that, ", "no, make that ", "oops, I meant ",
               "wait, no, ", "correction, ", "sorry, I meant "]
  fillers: [um, uh, like, okay so, you know, so, hmm, er, well]
  misheard: ["to|two", "two|to", "for|four", "four|for", "to|too", "right|write", "meters|metres"]

examples:
  - text: "Rise to 40 meters"
    steps:
      - {action: fly, speed: null, altitude: "40 meters", direction: up, distance: null, duration: null}
  - text: "Climb upward at 3 m/s for 8 seconds"
    steps:
      - {action: fly, speed: "3 m/s", altitude: null, direction: up, distance: null, duration: "8 seconds"}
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
