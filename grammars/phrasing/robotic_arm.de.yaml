# German phrasing of the robotic_arm (ontology/languages.py): how people say its commands in German.
# Only the words change: parameters, canonical values (`words` keys, the slots' values) and the
# wire format are the ontology's; a quantity's `typical` range is taken from the English file.
# Address: templates mix informal (du) and formal (Sie) forms and curt infinitives
# ("Greifer schließen"); the sentence-level pieces are mostly address-neutral.
language: de

actions:
  move_joint:
    # A joint's words carry their article, in the accusative every template says it in ("dreh
    # den Ellbogen", "heb die Schulter an"): German articles agree with the noun's gender, which a
    # template's own article could not. The templates therefore write no article before {joint_name}.
    say:
      - "dreh {joint_name} {direction:clockwise|counterclockwise} um {angle}[ mit {speed}]"
      - "dreh {joint_name} um {angle} {direction:clockwise|counterclockwise}[ mit {speed}]"
      - "rotiere {joint_name} {direction:clockwise|counterclockwise} um {angle}"
      - "dreh {joint_name} um {angle} {direction:clockwise|counterclockwise}[ mit einer Geschwindigkeit von {speed}]"
      - "dreh {joint_name:wrist|base} {direction:clockwise|counterclockwise} um {angle} weiter"
      - "lass {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise} rotieren"
      - "dreh {joint_name} {direction:clockwise|counterclockwise}[ mit {speed}]"
      - "heb {joint_name:shoulder|elbow|wrist}[ mit {speed}] um {angle} an{direction=up}"
      - "heb {joint_name:shoulder|elbow|wrist} {angle} hoch{direction=up}"
      - "senk {joint_name:shoulder|elbow|wrist}[ mit {speed}] um {angle} ab{direction=down}"
      - "lass {joint_name:shoulder|elbow|wrist} {angle} runter{direction=down}"
      - "beweg {joint_name} um {angle} {direction:up|down}[ mit {speed}]"
      - "beweg {joint_name} {angle} {direction}[ mit {speed}]"
      - "beuge {joint_name:elbow|wrist} um {angle} {direction:up|down}"
      - "kipp {joint_name:wrist|shoulder} um {angle} {direction:up|down}"
      - "schwenk {joint_name:shoulder|base} {direction:clockwise|counterclockwise} um {angle}[ mit {speed}]"
      - "beweg {joint_name} mit {speed} um {angle} {direction}"
      - "dreh {joint_name} um {angle}[ mit {speed}]"
      - "beweg {joint_name} um {angle}"
      - "dreh {joint_name} innerhalb von {duration} um {angle} {direction:clockwise|counterclockwise}"
      - "nimm dir {duration}, um {joint_name:shoulder|base} um {angle} {direction:clockwise|counterclockwise} zu schwenken"
      - "bring {joint_name:shoulder|elbow|wrist} in {duration} um {angle} {direction:up|down}"
      - "neige {joint_name:wrist|shoulder} {angle} {direction:up|down}"
      - "drehen Sie {joint_name} um {angle} {direction:clockwise|counterclockwise}[ mit {speed}]"
      - "bewegen Sie {joint_name} um {angle} {direction}"
      - "{joint_name} um {angle} {direction} drehen"
      - "{joint_name} {angle} {direction:up|down} bewegen"
    # the arm's own data only, not the other robots' (say_own), as in the English file
    say_own:
      - "dreh {joint_name} {direction:clockwise|counterclockwise} um {angle} binnen {duration}"
      - "dreh {joint_name} um {angle} {direction:clockwise|counterclockwise}, und zwar innerhalb von {duration}"
      - "lass {joint_name} in {duration} um {angle} {direction:clockwise|counterclockwise} rotieren"
      - "dreh {joint_name} in einer Bewegung von {duration} um {angle} {direction:clockwise|counterclockwise}"
    words:
      joint_name:
        base: [die Basis, den Sockel, das Basisgelenk, den Drehteller, das Karussell]
        shoulder: [die Schulter, das Schultergelenk]
        elbow: [den Ellbogen, den Ellenbogen, das Ellbogengelenk]
        wrist: [das Handgelenk, die Hand]
        gripper: [den Greifer, die Greifzange, die Zange]
      direction:
        clockwise: [im Uhrzeigersinn, nach rechts, rechtsherum]
        counterclockwise: [gegen den Uhrzeigersinn, nach links, linksherum, entgegen dem Uhrzeigersinn]
        up: [nach oben, aufwärts, hoch]
        down: [nach unten, abwärts, runter]
    quantity:
      angle: {}
      speed: {}
      duration: {}

  extend_arm:
    # separable verbs ("ausfahren"): the particle ends the clause, an optional speed comes before it
    say:
      - "fahr den Arm[ mit {speed}] um {extension_length} aus"
      - "fahr den Arm {extension_length} aus"
      - "streck dich {extension_length} nach vorne"
      - "streck den Arm[ mit einer Geschwindigkeit von {speed}] um {extension_length} aus"
      - "fahr[ mit {speed}] {extension_length} aus"
      - "schieb den Arm {extension_length} raus"
      - "verlängere den Arm um {extension_length}"
      - "fahr den Arm aus"
      - "fahr den Arm mit {speed} aus"
      - "streck dich[ mit {speed}] um {extension_length} nach vorne"
      - "schieb den Unterarm {extension_length} heraus"
      - "schieb den Arm innerhalb von {duration} {extension_length} raus"
      - "nimm dir {duration}, um {extension_length} weit auszufahren"
      - "fahren Sie den Arm um {extension_length} aus"
      - "Arm um {extension_length} ausfahren"
      - "streck den Arm aus"
    say_own:
      - "dehne den Arm[ mit {speed}] um {extension_length}"
      - "verlängere den Arm {extension_length}"
      - "fahr den Teleskoparm {extension_length} aus"
      - "mach den Arm {extension_length} länger"
      - "erhöhe deine Reichweite um {extension_length}"
      - "fahr innerhalb von {duration} {extension_length} aus"
      - "den Arm in {duration} um {extension_length} ausfahren"
    quantity:
      extension_length: {}
      speed: {}
      duration: {}

  grip_object:
    # a grip's time is always said after "für", so that every form of quantity.duration.slot fits
    say:
      - "greif das Objekt mit einer Kraft von {force}[ für {duration}]"
      - "pack das Objekt mit {force}"
      - "schließ den Greifer mit {force}[ für {duration}]"
      - "greif das Objekt"
      - "fass das Objekt mit einer Kraft von {force}"
      - "greif das Objekt[ für {duration}]"
      - "wende eine Greifkraft von {force} an"
      - "halte das Objekt für {duration} mit {force}"
      - "heb das Objekt mit einer Kraft von {force} auf"
      - "heb das Objekt mit einer Kraft von {force} an"
      - "nutze eine Kraft von {force}, um das Objekt zu halten"
      - "klemm das Objekt mit {force} ein"
      - "greif es mit {force}[ für {duration}]"
      - "schließ den Greifer"
      - "drück das Objekt mit {force} zusammen"
      - "pack das Teil mit einer Kraft von {force}"
      - "schnapp es dir"
      - "heb es mit {force} auf"
      - "wende {force} an, um das Objekt aufzuheben"
      - "mach die Klaue zu"
      - "schließ die Klaue ganz"
      - "greifen Sie das Objekt mit {force}[ für {duration}]"
      - "Greifer schließen"
      - "pack zu"
      - "fass es mit {force} an"
      - "das Objekt mit {force} greifen"
    say_own:
      - "nutze {force}, um das Teil anzuheben"
      - "heb es mit {force} an"
      - "heb das Werkstück mit {force} hoch"
    quantity:
      force: {}
      # after "für" (QuantityPhrasing.slot): "für einen Zeitraum von 10 Sekunden"; "genau" stands
      # for English "a full", since "volle {q}" does not fit a singular ("für volle eine Sekunde")
      duration: {slot: ["{q}", "{q}", "{q}", "einen Zeitraum von {q}", "eine Dauer von {q}", "insgesamt {q}",
                        "genau {q}", "die Dauer von {q}"]}

  release_grip:
    say: ["lass das Objekt los", "lass los", "öffne den Greifer", "löse deinen Griff", "lass das Objekt fallen",
          "lass es los", "gib es frei", "lass den Gegenstand los", "öffne die Klaue", "löse den Griff",
          "leg das Objekt ab und lass los", "mach die Hand auf", "Greifer öffnen", "loslassen", "lassen Sie los",
          "öffnen Sie den Greifer", "gib das Teil frei", "mach den Greifer auf"]

  set_orientation:
    # predicative forms only ("stell das Werkzeug senkrecht"): an attributive adjective would
    # have to be inflected ("in die senkrechte Position"), which a slot cannot do
    say:
      - "stell die Ausrichtung auf {orientation:horizontal}"
      - "dreh den Greifer {orientation}"
      - "richte den Endeffektor {orientation} aus"
      - "stell den Greifer {orientation}"
      - "stell das Werkzeug {orientation:upright|horizontal|inverted}"
      - "richte den Greifer {orientation:upright|downward}"
      - "Ausrichtung: {orientation}"
      - "neue Orientierung: {orientation}"
      - "dreh den Endeffektor {orientation:upright|horizontal|inverted}"
      - "halte das Werkzeug {orientation}"
      - "richten Sie den Greifer {orientation} aus"
      - "Greifer {orientation} ausrichten"
      - "bring den Greifer {orientation:upright|horizontal|inverted} in Stellung"
    words:
      orientation:
        upright: [senkrecht, aufrecht, gerade nach oben, nach oben]
        horizontal: [waagerecht, waagrecht, horizontal, flach]
        downward: [nach unten, gerade nach unten, senkrecht nach unten]
        inverted: [kopfüber, umgedreht, über Kopf]

phrasing:
  # prefixes take an imperative after them, so the polite frames end with a colon
  prefix: ["bitte ", "Arm, ", "Roboter, ", "Roboterarm, ", "okay, ", "jetzt ", "so, ", "sei so gut und ",
           "mach bitte Folgendes: ", "kannst du bitte Folgendes machen: ", "los, "]
  suffix: [" bitte", " jetzt", ", danke", " vorsichtig", " behutsam", ", vielen Dank"]
  joiners: [", dann ", " und dann ", " und ", ", ", ". Dann ", ". Danach ", "; ", ", anschließend ",
            ", danach ", ". "]
  first: ["zuerst ", "als Erstes ", "zunächst "]
  last: [", zum Schluss ", ". Zum Schluss ", " und zum Schluss ", ", schließlich "]
  # {a} and {b} are imperative clauses, kept whole ("nachdem du ..." would need the verb at the
  # end; German has no gerund, so {a_ing} is not used)
  after: ["zuerst {a}, danach {b}", "{b}, aber vorher {a}", "erst {a}, dann {b}", "{a}, und wenn du fertig bist, {b}",
          "{b}, aber zuerst {a}", "{a}; sobald das erledigt ist, {b}"]
  # as in the English file: 12 % of the samples are outside parts only
  outside_share: 0.12
  outside:
    - wink mal Hallo
    - lackier die Platte
    - schweiß die Naht
    - gieß das Wasser ein
    - sortier die Teile nach Farbe
    - tanz
    - scann den Barcode
    - wisch den Tisch ab
    - stapel die Kisten
    - schraub den Bolzen ein
    - kehr in die Startposition zurück
    - mach ein Foto von dem Teil
    - miss die Temperatur
    - "fahr zu X {n}, Y {n}, Z {n}"
    - "geh zum Punkt X:{n}, Y:{n}, Z:{n}"
    - "steuere x={n} y={n} z={n} an"
    - "positioniere den Endeffektor bei X:{n}, Y:{n}, Z:{n}"
    - "beweg den Greifer zu ({n}, {n}, {n})"
    - "platziere das Werkzeug bei X {n} Y {n} Z {n} mit {speed}"
    - "setz die Spitze auf {n}, {n}, {n}"
    - "schick den Greifer in {time} zu x {n} y {n} z {n}"
    - "fahr mit {speed} den Punkt ({n}, {n}, {n}) an"
    - "wechsle zur Koordinate X={n}, Y={n}, Z={n}"
    - "heb das Teil an, bis es {length} hoch ist"
    - heb das Teil {length} vom Tisch ab
    - bring das Werkstück auf {length} über der Werkbank
    - heb es auf {length} an
    - hiev das Teil auf {length} hoch
    - bring das Stück auf {length} Höhe
    - bring das Objekt {length} nach oben
    - trag das Objekt bis auf {length} über dem Boden
    - lass das Teil {length} über der Werkbank schweben
    - fahr den Arm {length} ein
    - zieh den Arm {length} ein
    - mach den Arm {length} kürzer
    - zieh den Arm ganz ein
    - zieh ihn um {length} zurück
    - verringere deine Reichweite um {length}
    - fahr den Arm mit {speed} um {length} ein
    - gleite {length} seitwärts
    - fahr mit {speed} eine Linie entlang
    - fahr mit {speed} quer über die Werkbank
    - schüttle das Teil {time} lang
    - geh in Bereitschaftsstellung
    - fahr in die Grundstellung
    - schwimm
    - spiel Klavier
    - zieh dich {length} zurück
    - verschieb das Teil {length} nach links
    - Arm komplett einfahren
  ending:
    - lass es zehn Sekunden lang dort
    - bleib 5 Sekunden so
    - beweg dich 3 Sekunden lang nicht
    - bleib ein paar Sekunden so
    - warte dort zwanzig Sekunden
    # "... und halten" adds no step (an extension or a turn that is then held)
    - halten
    - halt es dort
    - halte diese Position
    - halt es ruhig
    - bleib in dieser Stellung
    - halt still
    - so halten
    - Position halten
  nothing:
    - was hältst du gerade?
    - wie stark ist dein Griff?
    - guten Morgen
    - bist du bereit?
    - gute Arbeit
    - wie viele Gelenke hast du?
    - danke, das war super
    - Moin
    - wie heißt du?
    - bist du kalibriert?
  repeat: ["{n} Mal", "{n} Mal hintereinander", "{n} Mal nacheinander", "und das {n} Mal", "{n} Mal bitte",
           "insgesamt {n} Mal", "und mach das {n} Mal"]
  again: [", und mach das noch mal", ". Mach es noch einmal", ", dann wiederhol das", ", und noch einmal",
          ". Wiederhole es", ", dann das Gleiche noch mal", " und dann noch einmal", ". Und gleich noch mal"]
  correction: ["nein warte, ", "ach nein, eigentlich ", "ich meine, ", "sorry, ", "vergiss das, ", "nein, lieber ",
               "hoppla, ich meinte ", "warte, nein, ", "Korrektur: ", "Entschuldigung, ich meinte ", "äh nein, ",
               "Moment, doch lieber "]
  fillers: [äh, ähm, öhm, also, hm, na ja, tja, sozusagen, quasi, irgendwie, weißt du, okay also, ne]
  # "word|as written": homophones and recogniser slips
  misheard: ["vier|für", "für|vier", "grad|grat", "mal|mahl", "das|dass", "dass|das", "seit|seid",
             "wieder|wider", "zentimeter|zentimetern", "sekunden|sekunde", "zwei|zwo", "ellbogen|ellenbogen"]
