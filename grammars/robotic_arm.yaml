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
    # A time said instead of a speed ("90 degrees in 3 seconds") is copied (decode-only, wire: none)
    # and convert.py divides: speed = angle / duration. ROSGPT's move_joint has no duration.
    rate: {target: speed, numerator: angle, denominator: duration}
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
      - name: duration
        type: quantity
        dimension: time
        minimum: 0
        wire: none
        description: how long the turn takes, in seconds (becomes the speed)
      - {name: unit, type: const, value: degrees}
      - {name: unit_speed, type: const, value: degrees/s}
    phrasing:
      say:
        - "rotate the {joint_name} joint {direction:clockwise|counterclockwise} by {angle}[ at {speed}]"
        - "rotate the {joint_name} joint by {angle} {direction:clockwise|counterclockwise}[ at {speed}]"
        - "turn the {joint_name} {direction:clockwise|counterclockwise} {angle}"
        - "turn the {joint_name} joint {angle} {direction:clockwise|counterclockwise}[ at a speed of {speed}]"
        - "twist the {joint_name:wrist|base} {direction:clockwise|counterclockwise} by {angle}"
        - "spin the {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise}"
        - "rotate the {joint_name} {direction:clockwise|counterclockwise}[ at {speed}]"
        - "raise the {joint_name:shoulder|elbow|wrist} by {angle}{direction=up}[ at {speed}]"
        - "lift the {joint_name:shoulder|elbow|wrist} {angle}{direction=up}"
        - "lower the {joint_name:shoulder|elbow|wrist} by {angle}{direction=down}[ at {speed}]"
        - "drop the {joint_name:shoulder|elbow|wrist} {angle}{direction=down}"
        - "move the {joint_name} joint {direction:up|down} by {angle}[ at {speed}]"
        - "move the {joint_name} {direction} {angle}[ at {speed}]"
        - "bend the {joint_name:elbow|wrist} {direction:up|down} {angle}"
        - "tilt the {joint_name:wrist|shoulder} {direction:up|down} by {angle}"
        - "swing the {joint_name:shoulder|base} {direction:clockwise|counterclockwise} by {angle}[ at {speed}]"
        - "move the {joint_name} joint {angle} at {speed} {direction}"
        - "rotate the {joint_name} joint by {angle}[ at {speed}]"
        - "move the {joint_name} {angle}"
        - "turn the {joint_name} {direction:clockwise|counterclockwise} {angle} over {duration}"
        - "take {duration} to swing the {joint_name:shoulder|base} {angle} {direction:clockwise|counterclockwise}"
        - "bring the {joint_name:shoulder|elbow|wrist} {direction:up|down} {angle} in {duration}"
      # added for the arm's third model: its own data only, not the other robots' (say_own)
      say_own:
        - "rotate the {joint_name} joint {direction:clockwise|counterclockwise} by {angle} within {duration}"
        - "turn the {joint_name} {angle} {direction:clockwise|counterclockwise} within {duration}"
        - "give the {joint_name} a {angle} {direction:clockwise|counterclockwise} turn lasting {duration}"
      words:
        direction:
          clockwise: [to the right, in a clockwise direction]
          counterclockwise: [to the left, in a counterclockwise direction, counter-clockwise, anti-clockwise]
          up: [upwards, upward]
          down: [downwards, downward]
      quantity:
        angle: {typical: [5, 180]}
        speed: {typical: [2, 60]}
        duration: {typical: [1, 20]}

  - name: extend_arm
    description: extend (or retract) the arm by a length, at a speed
    rate: {target: speed, numerator: extension_length, denominator: duration}  # "10 cm in 5 s": 2 cm/s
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
      - name: duration
        type: quantity
        dimension: time
        minimum: 0
        wire: none
        description: how long the extension takes, in seconds (becomes the speed)
      - {name: unit_length, type: const, value: centimeters}
      - {name: unit_speed, type: const, value: cm/s}
    phrasing:
      say:
        - "extend the arm by {extension_length}[ at {speed}]"
        - "extend the arm {extension_length}"
        - "reach out {extension_length}"
        - "stretch the arm out by {extension_length}[ at a speed of {speed}]"
        - "extend {extension_length}[ at {speed}]"
        - "push the arm out {extension_length}"
        - "lengthen the arm by {extension_length}"
        - "extend the arm"
        - "extend the arm at {speed}"
        - "reach forward by {extension_length}[ at {speed}]"
        - "slide the forearm out {extension_length}"
        - "push the arm out {extension_length} over {duration}"
        - "take {duration} to reach out {extension_length}"
      # added for the arm's third model: its own data only, not the other robots' (say_own)
      say_own:
        - "expand the arm {extension_length}[ at {speed}]"
        - "elongate the arm {extension_length}"
        - "protract the arm {extension_length}"
        - "make the arm {extension_length} longer"
        - "increase your reach by {extension_length}"
        - "extend out {extension_length} within {duration}"
      quantity:
        extension_length: {typical: [1, 60]}
        speed: {typical: [0.5, 20]}
        duration: {typical: [1, 20]}

  - name: grip_object
    description: close the gripper on the object with a force, for a time
    params:
      - name: force
        type: quantity
        dimension: force
        wire: typed
        minimum: 0
        maximum: 300        # ROSGPT's commands grip with up to 25 kgf (245 N)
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
    phrasing:
      say:
        - "grip the object with a force of {force}[ for {duration}]"
        - "grab the object with {force}"
        - "close the gripper with {force}[ for {duration}]"
        - "grasp the object"
        - "grasp the object with a force of {force}"
        - "grip the object[ for {duration}]"
        - "apply a grip force of {force}"
        - "hold the object with {force} for {duration}"
        - "pick up the object with a force of {force}"
        - "lift the object with a force of {force}"
        - "use a force of {force} to hold the object"
        - "clamp the object with {force}"
        - "grip it with {force}[ for {duration}]"
        - "close the gripper"
        - "squeeze the object with {force}"
        - "take hold of the part with a force of {force}"
        - "grab it"
        - "pick it up using {force}"
        - "apply {force} to pick the object up"
        - "clamp the claw shut"
        - "close the claw fully"
      # added for the arm's third model: its own data only, not the other robots' (say_own)
      say_own:
        - "use {force} to raise the part"
        - "raise it using {force}"
      quantity:
        force: {typical: [1, 50]}
        # "for {duration}" was the only way a grip's time was said: the third model kept the
        # default 2 s for "for a period of 10 seconds" (four dev rows its predecessor had right;
        # the run trained with these forms got them back)
        duration: {typical: [1, 30], slot: ["{q}", "{q}", "{q}", "a period of {q}", "a duration of {q}", "a total of {q}", "a full {q}"]}

  - name: release_grip
    description: open the gripper and let go of the object
    params: []
    phrasing:
      say: ["release the object", "let go", "open the gripper", "release your grip", "drop the object",
            "let it go", "release it", "let go of the object", "open the claw", "release the grip",
            "put the object down and let go", "open your hand"]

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
    phrasing:
      say:
        - "set the orientation to {orientation}"
        - "turn the gripper {orientation}"
        - "orient the end effector {orientation}"
        - "make the gripper {orientation}"
        - "put the tool in the {orientation:upright|horizontal|inverted} position"
        - "point the gripper {orientation:upright|downward}"
        - "change the orientation to {orientation}"
        - "rotate the end effector to {orientation:upright|horizontal|inverted}"
        - "hold the tool {orientation}"
      words:
        orientation:
          upright: [vertical, pointing up, straight up]
          horizontal: [level, flat]
          downward: [pointing down, straight down]
          inverted: [upside-down]

# Sentence-level phrasing for the training-data generator (docs/ontology.md).
phrasing:
  prefix: ["please ", "arm, ", "robot, ", "could you ", "I want you to ", "now ", "okay, ", "kindly "]
  suffix: [" please", " now", ", thanks", " carefully"]
  joiners: [", then ", " and then ", " and ", ", ", ". Then ", ". After that, ", "; ", ", next "]
  first: ["first ", "first, "]
  last: [", finally ", ". Finally, ", " and finally "]
  after: ["after you {a}, {b}", "once you {a}, {b}", "{a} before you {b}", "after {a_ing}, {b}"]
  # An arm is asked for much it cannot do (positions, heights, retractions): 12 % of the samples are
  # outside parts only (the default is 4 %), besides the outside parts mixed into sequences.
  outside_share: 0.12
  outside:  # {n}, {length}, {speed}, {time}: drawn anew per sample (training/data.py)
    - wave hello
    - paint the panel
    - weld the seam
    - pour the water
    - sort the parts by color
    - dance
    - scan the barcode
    - wipe the table
    - stack the boxes
    - screw in the bolt
    - return to the starting position
    - take a picture of the part
    - measure the temperature
    - move to X {n}, Y {n}, Z {n}
    - go to the point X:{n}, Y:{n}, Z:{n}
    - head for x={n} y={n} z={n}
    - position the end effector at X:{n}, Y:{n}, Z:{n}
    - move the gripper to ({n}, {n}, {n})
    - place the tool at X {n} Y {n} Z {n} moving at {speed}
    - put the tip at {n}, {n}, {n}
    - send the gripper to x {n} y {n} z {n} in {time}
    - reach the point ({n}, {n}, {n}) at {speed}
    - shift over to coordinate X={n}, Y={n}, Z={n}
    - bring the part up until it is {length} high
    - raise the part {length} off the table
    - get the piece up to {length} over the bench
    - lift it up to {length}
    - hoist the part up to {length}
    - elevate the piece to {length}
    - bring the object {length} up
    - carry the object up to {length} above the floor
    - keep the part {length} above the bench
    - retract {length}
    - draw the arm in {length}
    - make the arm {length} shorter
    - pull the arm all the way in
    - pull it back by {length}
    - shorten your reach by {length}
    - bring the arm in {length} at {speed}
    - glide sideways {length}
    - travel along a line at {speed}
    - sweep across the bench at {speed}
    - shake the part for {time}
    - return to standby
    - return to home position
    - swim
    - play the piano
  ending:
    - leave it there for ten seconds
    - stay like this for 5 seconds
    - don't move for 3 seconds
    - stay like that for a few seconds
    - wait there for twenty seconds
    # "... and hold" adds no step (an extension or a turn that is then held). The four grips "for a
    # period of T" that the arm's third model lost were not these endings' doing: a run with them
    # and the grip's slot forms (above) got all four back (docs/training.md).
    - hold
    - hold it there
    - hold that position
    - keep it still
    - stay in that pose
    - hold steady
  nothing:
    - what are you holding?
    - how strong is your grip?
    - good morning
    - are you ready?
    - nice work
    - how many joints do you have?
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
  - text: "Turn the elbow up by 20 degrees at 5 degrees per second"
    steps:
      - {action: move_joint, joint_name: elbow, angle: "20 degrees", direction: up, speed: "5 degrees per second",
         duration: null}
  - text: "Reach out 12 cm, then close the gripper with 8 newtons"
    steps:
      - {action: extend_arm, length: "12 cm", speed: null, duration: null}
      - {action: grip_object, force: "8 newtons", duration: null}
  - text: "Let go of it and point the tool straight down"
    steps:
      - {action: release_grip}
      - {action: set_orientation, orientation: downward}
  - text: "What time is it?"
    steps: []
