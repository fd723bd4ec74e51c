# German phrasing of the uav (ontology/languages.py): how people say its commands in German.
# Only the words change: parameters, canonical values (`words` keys, the slots' values) and the
# wire format are the ontology's; a quantity's `typical` range is taken from the English file.
# Address: templates mix informal (du) and formal (Sie) forms and curt infinitives
# ("auf 50 Meter steigen"); the sentence-level pieces are mostly address-neutral.
language: de

actions:
  navigate_to_point:
    say: ["flieg zu {coordinates}", "navigiere zu {coordinates}", "flieg zum Punkt {coordinates}",
          "steuere die Koordinaten {coordinates} an", "begib dich zu {coordinates}", "flieg zum Wegpunkt {coordinates}",
          "navigiere zur Position {coordinates}", "flieg die Koordinaten {coordinates} an",
          "beweg dich zur Position {coordinates}", "erreiche den Punkt {coordinates}",
          "mach dich auf den Weg zu {coordinates}", "nimm Kurs auf {coordinates}",
          "flieg rüber zum Punkt bei {coordinates}", "fliegen Sie zu {coordinates}",
          "fliegen Sie den Punkt {coordinates} an", "Koordinaten {coordinates} anfliegen",
          "zum Wegpunkt {coordinates} fliegen", "setz Kurs auf {coordinates}", "ab zu den Koordinaten {coordinates}",
          "flieg nach {coordinates}", "Ziel: {coordinates}"]

  fly:
    # a time is always said after "für", so that every form of quantity.duration.slot fits it
    # ("für die nächsten 20 Minuten", "für einen Zeitraum von 2 Minuten")
    say:
      - "flieg {direction:north|south|east|west|forward|backward|left|right}[ mit {speed}] für {duration}"
      - "flieg für {duration} {direction:north|south|east|west|forward|backward|left|right}[ mit {speed}]"
      - "halte für {duration} Kurs {direction:north|south|east|west}[ mit {speed}]"
      - "flieg {direction:north|south|east|west|forward|backward|left|right}[ mit {speed}]"
      - "beweg dich für {duration} {direction:forward|backward|left|right}"
      - "flieg mit einer Geschwindigkeit von {speed} {direction:north|south|east|west}[ für {duration}]"
      - "flieg im Reiseflug {direction:north|south|east|west|forward}[ mit {speed}] für {duration}"
      - "flieg in einer Höhe von {altitude} {direction:north|south|east|west|forward}[ mit {speed}][ für {duration}]"
      - "flieg {direction:north|south|east|west|forward} in {altitude} Höhe[ mit {speed}][ für {duration}]"
      - "flieg {direction:north|south|east|west|forward|backward|left|right} mit {speed}[ für {duration}]"
      - "halte eine Höhe von {altitude} und flieg für {duration} {direction:north|south|east|west|forward}"
      - "flieg mit {speed} {direction:north|south|east|west|forward|backward}[ für {duration}]"
      - "fliegen Sie für {duration} {direction:north|south|east|west|forward|backward|left|right}"
      - "drifte für {duration} {direction:left|right}"
      - "flieg für {duration}[ mit {speed}]"
      - "flieg mit {speed} für {duration}"
      - "flieg für {duration} weiter"
      - "für {duration} {direction:north|south|east|west|forward|backward|left|right} fliegen"
      - "steig auf {altitude}{direction=up}[ mit {speed}]"
      - "geh auf {altitude} hoch{direction=up}"
      - "steig auf eine Höhe von {altitude}{direction=up}"
      - "flieg hoch auf {altitude}{direction=up}[ mit {speed}]"
      - "steig auf eine Flughöhe von {altitude}{direction=up}[ mit einer Steigrate von {speed}]"
      - "steig auf {altitude} Höhe{direction=up}"
      - "erhöhe deine Flughöhe auf {altitude}{direction=up}"
      - "gewinne an Höhe, bis du {altitude} erreichst{direction=up}"
      - "heb ab und steig auf {altitude}{direction=up}"
      - "führe[ mit {speed}] einen senkrechten Steigflug auf {altitude} durch{direction=up}"
      - "steigen Sie auf {altitude}{direction=up}"
      - "auf {altitude} steigen{direction=up}"
      - "sink auf {altitude}{direction=down}[ mit {speed}]"
      - "sinke auf eine Höhe von {altitude}{direction=down}"
      - "verringere deine Flughöhe auf {altitude}{direction=down}"
      - "geh runter auf {altitude}{direction=down}"
      - "komm[ mit {speed}] auf {altitude} runter{direction=down}"
      - "reduziere deine Höhe auf {altitude}{direction=down}"
      - "gehen Sie auf {altitude} herunter{direction=down}"
      - "auf {altitude} sinken{direction=down}"
      - "steig[ mit {speed}] für {duration}{direction=up}"
      - "steig für {duration}{direction=up}[ mit {speed}]"
      - "geh für {duration} hoch{direction=up}"
      - "sink[ mit {speed}] für {duration}{direction=down}"
      - "geh für {duration} runter{direction=down}"
      - "flieg für {duration} {direction:up|down}[ mit {speed}]"
      - "flieg {direction:up|down} auf {altitude}"
      - "steig mit {speed}, bis du {altitude} erreichst{direction=up}"
      - "steig mit {speed} weiter, bis du auf {altitude} bist{direction=up}"
      - "flieg {distance} {direction:north|south|east|west|forward|backward|left|right}[ mit {speed}]"
      - "flieg {direction:north|south|east|west|forward|backward|left|right} {distance}[ mit {speed}]"
      - "flieg {direction:north|south|east|west|forward|backward|left|right} über eine Strecke von {distance}[ mit {speed}]"
      - "flieg insgesamt {distance} {direction:north|south|east|west|forward|backward}[ mit {speed}]"
      - "flieg {distance} weit {direction:north|south|east|west|forward}[ mit {speed}]"
      - "leg[ mit {speed}] {distance} {direction:north|south|east|west|forward} zurück"
      - "flieg {distance} mit Kurs {direction:north|south|east|west}[ und halte dabei {speed}]"
      - "flieg mal {distance} {direction:north|south|east|west|forward|backward|left|right}"
      - "beweg dich {distance} {direction:forward|backward|left|right}[ mit {speed}]"
      - "fliegen Sie {distance} {direction:north|south|east|west}[ mit {speed}]"
      - "flieg[ mit {speed}] {distance} weit"
      - "flieg mit {speed} {direction:forward}, bis du {distance} zurückgelegt hast"
      - "flieg {distance} {direction:forward} weiter[ und halte dabei {speed}]"
      - "{distance} {direction:north|south|east|west|forward|backward|left|right} fliegen"
    words:
      direction:
        forward: [geradeaus, vorwärts, nach vorne]
        backward: [rückwärts, nach hinten, zurück]
        left: [nach links, seitlich nach links, links]
        right: [nach rechts, seitlich nach rechts, rechts]
        north: [nach Norden, Richtung Norden, nordwärts, gen Norden]
        south: [nach Süden, Richtung Süden, südwärts, gen Süden]
        east: [nach Osten, Richtung Osten, ostwärts, gen Osten]
        west: [nach Westen, Richtung Westen, westwärts, gen Westen]
        up: [nach oben, aufwärts, senkrecht nach oben, hoch]
        down: [nach unten, abwärts, senkrecht nach unten, runter]
    quantity:
      speed: {}
      altitude: {}
      # after the template's own "für" (QuantityPhrasing.slot); the plain form three times in six
      duration: {slot: ["{q}", "{q}", "{q}", "die nächsten {q}", "einen Zeitraum von {q}", "insgesamt {q}",
                        "eine Dauer von {q}"]}
      distance: {}

  hover:
    # a time after "für", as in fly
    say:
      - "schwebe für {duration}"
      - "schwebe für {duration} auf der Stelle"
      - "halte für {duration} deine Position"
      - "bleib für {duration} in der Luft"
      - "schwebe[ in {altitude} Höhe] für {duration}"
      - "schwebe in {altitude} Höhe"
      - "schwebe in einer Höhe von {altitude}[ für {duration}]"
      - "halte deine Position für {duration}"
      - "bleib für {duration}, wo du bist"
      - "verharre für {duration} regungslos"
      - "schwebe"
      - "Position halten"
      - "schwebe auf der Stelle"
      - "schwebe weiter in {altitude} Höhe für {duration}"
      - "bleib für {duration} an einem Punkt in der Luft stehen"
      - "warte für {duration} in der Luft"
      - "dann warte für {duration} da oben"
      - "park für {duration} dort oben"
      - "bleib für {duration} da"
      - "häng für {duration} da oben rum"
      - "halte dich für {duration} ruhig in dieser Höhe"
      - "beweg dich für {duration} nicht"
      - "verweile für {duration} in der Luft"
      - "schweben Sie für {duration}"
      - "halten Sie für {duration} die Position"
      - "für {duration} schweben"
      - "geh in den Schwebeflug"
      - "Schwebeflug für {duration}"
    quantity:
      duration: {slot: ["{q}", "{q}", "{q}", "die nächsten {q}", "einen Zeitraum von {q}", "insgesamt {q}",
                        "eine Dauer von {q}"]}
      altitude: {}

  rotate:
    say:
      - "dreh dich {is_clockwise} um {angle}[ mit {angular_velocity}]"
      - "dreh dich {is_clockwise} um {angle} mit einer Winkelgeschwindigkeit von {angular_velocity}"
      - "dreh dich um {angle} {is_clockwise}"
      - "giere {is_clockwise} um {angle}[ mit {angular_velocity}]"
      - "rotiere {angle} {is_clockwise}[ mit {angular_velocity}]"
      - "dreh dich {is_clockwise}"
      - "dreh dich {angle} {is_clockwise}"
      - "dreh dich {is_clockwise} um {angle} mit einer Drehgeschwindigkeit von {angular_velocity}"
      - "mach eine Drehung um {angle} {is_clockwise}"
      - "dreh dich um {angle}"
      - "giere {is_clockwise}"
      - "schwenk {is_clockwise:true|false}"
      - "drehen Sie sich {is_clockwise} um {angle}"
      - "um {angle} {is_clockwise} drehen"
      - "rotiere auf der Stelle um {angle} {is_clockwise}[ mit {angular_velocity}]"
    words:
      is_clockwise:
        "true": [nach rechts, im Uhrzeigersinn, rechtsherum]
        "false": [nach links, gegen den Uhrzeigersinn, linksherum, entgegen dem Uhrzeigersinn]
    quantity:
      angle: {}
      angular_velocity: {}

  land:
    say: ["lande", "lande jetzt", "setz auf", "setz sanft auf", "lande in der Landezone", "lande bei {location}",
          "setz bei {location} auf", "lande am Punkt {location}", "komm runter und lande", "lande sicher",
          "lande auf dem Landeplatz", "mach eine Landung", "lande an den Koordinaten {location}",
          "kehr auf den Boden zurück", "führe eine Landung durch", "landen Sie", "landen Sie bei {location}",
          "landen", "Landung einleiten", "geh zur Landung über", "bei {location} landen"]

phrasing:
  # prefixes take an imperative after them, so the polite frames end with a colon
  prefix: ["bitte ", "Drohne, ", "hey Drohne, ", "hallo Drohne, ", "okay, ", "jetzt ", "los, ", "Achtung, ",
           "sei so gut und ", "mach bitte Folgendes: ", "kannst du bitte Folgendes machen: ", "so, "]
  suffix: [" bitte", " jetzt", ", danke", " sofort", ", vielen Dank", ", merci", " gleich"]
  joiners: [", dann ", " und dann ", " und ", ", ", ". Dann ", ". Danach ", "; ", ", anschließend ",
            ", danach ", ". "]
  first: ["zuerst ", "als Erstes ", "zunächst "]
  last: [", zum Schluss ", ". Zum Schluss ", " und zum Schluss ", ", schließlich "]
  # {a} and {b} are imperative clauses, kept whole ("nachdem du ..." would need the verb at the
  # end; German has no gerund, so {a_ing} is not used)
  after: ["zuerst {a}, danach {b}", "{b}, aber vorher {a}", "erst {a}, dann {b}", "{a}, und wenn du fertig bist, {b}",
          "{b}, aber zuerst {a}", "{a}; sobald das erledigt ist, {b}"]
  outside:
    - mach Luftaufnahmen
    - nimm ein Video von der Gegend auf
    - wirf die Nutzlast ab
    - flieg im Kreis
    - mach eine Fassrolle
    - flieg einen Looping
    - such die Gegend nach Personen ab
    - folge dem roten Auto
    - flieg im Zickzack
    - inspiziere die Brücke
    - besprüh das Feld
    - zähl die Kühe
    - schalte deine Kamera ein
    - lass deine Lichter blinken
    - liefere das Paket aus
    - starte die Aufnahme
    - such nach Überlebenden
    - kartiere das Gebiet
    - flieg {time} lang Loopings
    - mach {time} lang Fassrollen
    - flieg {time} lang im Kreis
    - zeichne 30 Sekunden lang eine Acht in den Himmel
    - mach eine Minute lang Kunstflugfiguren
    - flieg {time} lang Schlangenlinien
    - umkreise das Gebäude zweimal
    - umkreise den Turm in {length} Höhe
    - mach alle {time} ein Foto
    - nimm {time} lang Video auf
    - wirf alle {length} eine Markierung ab
    - filme den Fluss {time} lang mit {speed}
    - flieg eine Acht
    - kreise {time} lang über dem Feld
    - mach ein Selfie von uns
  nothing:
    - wie hoch kannst du fliegen?
    - wie ist dein Akkustand?
    - guten Morgen
    - ist es heute windig?
    - schöner Flug
    - wo bist du?
    - kannst du mich hören?
    - danke, das war super
    - Servus
    - wie weit kannst du fliegen?
    - hast du eine Kamera?
    - Moin, alles klar?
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
             "wieder|wider", "meter|metern", "sekunden|sekunde", "zwei|zwo", "osten|ostern"]
