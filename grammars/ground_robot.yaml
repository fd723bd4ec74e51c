# ROSGPT's ground-robot ontology (Koubaa 2023), as data. `rosgpt-local compile grammars/ground_robot.yaml`
# regenerates ground_robot.schema.json (the wire format) and ground_robot.decode.schema.json (the
# grammar the model is constrained to). See docs/ontology.md for every key.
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
    # How people say it: the training-data generator (rosgpt_local/training/data.py) composes
    # sentences from these lists; nothing about a robot's wording lives in code. Keys are
    # parameter names; "{q}" is a quantity as the text writes it ("2 feet", "forty-five degrees").
    phrasing:
      verbs: [move, move, go, drive, travel, roll, proceed, head, walk]
      words:                          # how each value is said, besides the grammar's own words
        is_forward:
          "true": [forward, forward, ahead, straight, straight ahead, forwards, to the front]
          "false": [backward, backward, back, backwards, in reverse]
      value_verbs:                    # verbs that also say a value ("back up" = backward)
        is_forward:
          "true": [advance, roll ahead, go straight, push forward, drive on, move ahead]
          "false": [back up, retreat, reverse, move back, drive back, roll back, back off]
      quantity:
        distance:
          typical: [0.2, 12]          # in the base unit (meters)
          say: ["{q}", "{q}", "{q}", "for {q}", "by {q}", "a distance of {q}", ", covering {q}",
                "a total of {q}",
                ", going {q}", ", traveling {q}", "for a distance of {q}"]
        duration:
          typical: [1, 60]
          say: ["for {q}", "for {q}", "during {q}", "for a duration of {q}", "{q}", "for a period of {q}",
                "for a time of {q}"]
          with: {distance: ["in {q}", "for {q}", "within {q}", "over {q}"]}
        linear_speed:
          typical: [0.1, 2]
          say: ["at {q}", "at {q}", "at a speed of {q}", "with a speed of {q}", "at a velocity of {q}",
                "at a constant speed of {q}", ", keeping a speed of {q}", "while holding a velocity of {q}",
                ", going {q}", "at a rate of {q}", "with a steady velocity of {q}"]
      manner: [quickly, slowly, carefully, at full speed, at top speed, gently, fast]   # no number: default speed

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
    phrasing:
      verbs: [rotate, turn, spin, pivot, yaw, swivel]
      words:
        is_clockwise:
          "true": [clockwise, right, to the right, to your right, in a clockwise direction, right-hand]
          "false": [counterclockwise, left, to the left, to your left, anticlockwise, counter-clockwise,
                    in a counterclockwise direction]
      quantity:
        angle:
          typical: [10, 720]
          say: ["{q}", "{q}", "by {q}", "through {q}"]
        duration:
          typical: [1, 30]
          say: ["for {q}", "for {q}", "during {q}", "{q}"]
          with: {angle: ["in {q}", "for {q}", "over {q}"]}
        angular_velocity:
          typical: [5, 90]
          say: ["at {q}", "at {q}", "at a speed of {q}", "with an angular speed of {q}", "at a rate of {q}",
                ", keeping a rate of {q}", "at a constant {q}"]
      value_verbs:
        is_clockwise:
          "true": [make a right turn, take a right, hang a right, turn rightwards, take a right turn]
          "false": [make a left turn, take a left, hang a left, turn leftwards, take a left turn]
      nouns: ["make a {q} turn", "do a {q} rotation", "perform a {q} turn", "execute a {q} rotation",
              "make a {q} rotation", "do a {q} spin",
              "carry out a {q} spin", "conduct a {q} maneuver", "complete a {q} turn", "do a {q} maneuver",
              "perform a {q} rotation", "execute a {q} turn"]      # the first one_of quantity, said as "90-degree"
      manner: [slowly, quickly, carefully, in place, on the spot]
      idioms:                          # whole phrases that mean fixed values
        - say: [turn around, do a u-turn, make a u-turn, about-face, face the other way, turn back,
                perform a U-turn, execute a U-turn, do a one-eighty, turn yourself around, spin around]
          set: {angle: "180 degrees"}
          then:                        # after turning around, "the opposite direction" is forward
            move: {is_forward: {"true": [in the opposite direction, the other way, back the way you came,
                                         in the other direction, the opposite way]}}
        - say: [do a full circle, make a complete turn, do a full rotation, turn all the way around,
                spin in a full circle, do a complete revolution, make one full turn]
          set: {angle: "360 degrees"}
        - say: ["spin in a circle {n} times", "do {n} full circles", "make {n} complete turns",
                "rotate all the way around {n} times", "turn a full circle {n} times", "rotate in a full circle {n} times", "do a full rotation {n} times",
                "go around in circles {n} times", "complete {n} full revolutions"]
          set: {angle: "{n} circles"}         # {n}: a count, said as "three", "3" or "twice"

  - name: go_to_goal
    description: drive to a named place of the house, avoiding walls
    params:
      - name: location
        type: place
        extract_as: place
        description: one of the known places
    phrasing:
      say: ["go to {location}", "go to {location}", "head to {location}", "navigate to {location}",
            "make your way to {location}", "drive to {location}", "move to {location}",
            "go over to {location}", "get to {location}", "proceed to {location}", "travel to {location}",
            "return to {location}", "go back to {location}", "come to {location}",
            "I need you in {location}", "take me to {location}", "find your way to {location}",
            "drive over to {location}", "roll over to {location}", "head over to {location}",
            "bring yourself to {location}", "get yourself to {location}", "come back to {location}",
            "I want you in {location}", "I'd like you in {location}", "be in {location}",
            "get over to {location}", "I need you to be in {location}"]
      place: ["the {name}", "the {name}", "the {name}", "{name}"]   # how a place word is said
      no_article: [home, base]                                      # "go home", not "go to the home"
      idioms:
        - say: [go home, head home, return home, come back home, go back home, get back home,
                return to your dock, go back to base, dock yourself, go and recharge]
          set: {location: docking station}

# Sentence-level phrasing for the training-data generator: filler around a command, the words
# that join steps, and what is outside the ontology (dropped) or asks for nothing ([]).
phrasing:
  prefix: ["please ", "could you please ", "can you ", "robot, ", "hey robot, ", "I want you to ",
           "I'd like you to ", "would you ", "kindly ", "okay robot, ", "now ", "go ahead and ",
           "hi robot, could you ", "robot, please ", "I need you to ", "alright, ", "listen, "]
  suffix: [" please", " now", ", thanks", " for me", ", thank you", " right away", " when you can"]
  joiners: [", then ", " then ", " and then ", " and ", ", ", ". Then ", ". After that, ", ", after that ",
            "; ", ", next ", ". Next, ", " and after that ", ", and then ", ". "]
  first: ["first ", "first, ", "to begin, ", "start by "]                 # "first A, then B"
  last: [", finally ", ". Finally, ", " and finally "]
  arrived: [". Once you are there, ", ", and once you are there ", ". When you get there, ",
            ", then when you arrive ", ". When you reach {place}, "]    # after a place step
  ending: [stop, stop there, come to a stop, halt, stay there, stand still, stop moving, wait there,
           come to a complete stop, hold still, remain there, freeze in place, stay put, rest,
           bring yourself to a stop, come to a halt, come to a sudden halt, come to a standstill,
           bring yourself to a halt, come to a full stop, stop right there, stop immediately,
           bring yourself to a quick stop, come to rest]
  after: ["after you {a}, {b}", "{b} after you {a}", "once you {a}, {b}",
          "before you {b}, {a}", "{a} before you {b}", "after {a_ing}, {b}", "{b} after {a_ing}"]
  outside:                              # parts no action covers: dropped, the rest keeps its order
    - take a photo
    - make pizza
    - water the plants
    - vacuum the floor
    - fetch my keys
    - play some music
    - call my mother
    - bake a cake
    - wash the dishes
    - feed the cat
    - turn on the radio
    - turn the volume down
    - raise your arm
    - fly to the roof
    - climb the stairs
    - blink your lights
    - say hello to everyone
    - count to ten
    - look for my phone
    - check the temperature
    - scan the room
    - grab a soda from the fridge
    - wait for me
    - film the living room
    - tell me what you see
    - close the window
    - charge your phone
    - dance for a bit
    - draw a square on the floor
    - lift the box
    - hover for 5 seconds
    - jump over the cable
    - look behind you
    - wave your right arm
    - point to the left
    - release the balloon behind you
    - signal to the right
    - fly up 2 meters
    - rise 50 centimeters
    - move diagonally
    - drive in a circle for 10 seconds
    - follow a curved path
    - move in a wavy line for 4 seconds
    - float upward 3 feet
    - launch a small drone
    - release the drone on your back
    - deploy a drone behind you
    - let a drone fly off your back
    - open the release hatch
    - drop the package behind you
    - beep twice
    - honk your horn
    - flash your lights three times
    - sound the alarm
    - beep three times
    - whistle twice
    - go to the {absent}
    - visit the {absent}
  absent_places: [garage, garden, attic, basement, balcony, backyard, laundry room, hallway, pantry, patio]
  nothing:                              # texts that ask for no action at all
    - good morning
    - how are you doing today?
    - what's your name?
    - what is the weather like outside?
    - I'm so tired today
    - are you listening?
    - nice job, robot
    - who built you?
    - what can you do?
    - can you hear me?
    - where is the bathroom?
    - is the kitchen clean?
    - how big is the office?
    - the bedroom is upstairs
    - that was great, thanks
    - forget it
    - wait
    - halt
    - stop
    - stay still
    - freeze
    - do nothing
    - cancel that
    - remain where you are
    - hold your position
    - what did you say?
    - I'm going to the kitchen
    - my friend is in the living room
    - do you like music?
    - play a song
    - sing happy birthday
    - take a photo of me
    - make me a sandwich
    - explain how you work
    - don't go anywhere
    - do not turn yet
    - please do not move to the kitchen
  # How people really talk (training/phenomena.py rewrites samples with these).
  repeat: ["{n} times", "{n} times in a row", "{n} times over", "and do it {n} times", "{n} times please"]
  again: [", and do that again", ". Do it again", ", then repeat that", ", and once more", ". Repeat it",
          ", then do the same again", " and then one more time"]
  correction: ["no wait, ", "actually, ", "I mean ", "sorry, ", "scratch that, ", "no, make that ", "oops, I meant ",
               "wait, no, ", "correction, ", "sorry, I meant "]
  fillers: [um, uh, like, okay so, you know, so, hmm, er, well]
  misheard: ["to|two", "two|to", "for|four", "four|for", "to|too", "right|write", "meters|metres"]
  return_home: ["go back to where you started", "return to your starting point", "head back to where you began",
                "go back to the start", "come back to where you set off from", "return to where you were at first",
                "go back where you came from at the beginning", "back to your starting spot"]
  leave: ["leave {place} and ", "get out of {place} and ", "once you're out of {place}, ", "exit {place}, then ",
          "move out of {place} and "]

# Few-shot examples, written in the decoding format (what the model writes). They are validated
# against the compiled grammar when the ontology loads, and are never scored (benchmarks/README).
examples:
  - text: "Drive over to the office"
    steps:
      - {action: go_to_goal, place: office}
  - text: "Roll forward 2.5 meters"
    steps:
      - {action: move, direction: forward, distance: "2.5 meters", duration: null, speed: null}
  - text: "pivot to the right"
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
  - text: "navigate to the bedroom, please"
    steps:
      - {action: go_to_goal, place: bedroom}
