# German phrasing of the ground_robot (ontology/languages.py): how people say its commands in German.
# Only the words change: parameters, canonical values (idioms' `set`, `words` keys) and the wire
# format are the ontology's; a quantity's `typical` range is taken from the English file.
# Address: action verbs and templates mix informal (du) and formal (Sie) forms; the sentence-level
# pieces below are mostly address-neutral, so that a formal clause does not meet an informal frame.
language: de

actions:
  move:
    # the generator puts the verb first ("fahr zwei Meter rückwärts"): imperatives, du and Sie
    verbs: [fahr, fahr, fahre, fahr mal, beweg dich, bewege dich, roll, rolle, geh, lauf,
            fahren Sie, bewegen Sie sich, rollen Sie]
    words:
      is_forward:
        "true": [vorwärts, vorwärts, nach vorne, nach vorn, geradeaus, geradeaus weiter, voraus,
                 in Fahrtrichtung, weiter nach vorne]
        "false": [rückwärts, rückwärts, zurück, nach hinten, im Rückwärtsgang, retour, in Rückwärtsrichtung]
    value_verbs:
      is_forward:
        "true": [fahr geradeaus, fahr weiter, rück vor, roll nach vorne, fahr nach vorn, fahren Sie vor,
                 beweg dich vorwärts, schieb dich vor]
        "false": [setz zurück, fahr zurück, roll zurück, weich zurück, fahr rückwärts, setzen Sie zurück,
                  stoß zurück, fahr retour, zieh dich zurück]
    quantity:
      distance:
        say: ["{q}", "{q}", "{q}", "um {q}", "eine Strecke von {q}", ", und zwar {q}", "insgesamt {q}",
              ", {q} weit", "{q} weit", "über eine Strecke von {q}", "auf einer Strecke von {q}", "genau {q}"]
      duration:
        say: ["{q} lang", "{q} lang", "für {q}", "für {q}", "während {q}", "für die Dauer von {q}", "{q}",
              "über einen Zeitraum von {q}", "für einen Zeitraum von {q}"]
        with: {distance: ["in {q}", "in {q}", "innerhalb von {q}", "binnen {q}", "über einen Zeitraum von {q}"]}
      linear_speed:
        say: ["mit {q}", "mit {q}", "mit einer Geschwindigkeit von {q}", "bei einer Geschwindigkeit von {q}",
              "mit einem Tempo von {q}", "mit einer konstanten Geschwindigkeit von {q}", ", und halte dabei {q}",
              ", wobei du {q} beibehältst", "mit konstant {q}", "mit gleichbleibend {q}", ", Geschwindigkeit {q}",
              ", Tempo {q}"]
    manner: [schnell, langsam, vorsichtig, mit Vollgas, mit Höchstgeschwindigkeit, sachte, zügig, gemächlich,
             behutsam, im Schneckentempo, flott]

  rotate:
    # not "wende": alone it is the U-turn idiom below
    verbs: [dreh dich, dreh dich, drehe dich, dreh, rotiere, schwenk, schwenke, dreh dich mal, dreh mal,
            drehen Sie sich, rotieren Sie, schwenken Sie]
    words:
      is_clockwise:
        "true": [im Uhrzeigersinn, rechts, nach rechts, nach rechts, rechtsherum, rechtsrum,
                 in Uhrzeigerrichtung, nach rechts herum]
        "false": [gegen den Uhrzeigersinn, links, nach links, nach links, linksherum, linksrum,
                  entgegen dem Uhrzeigersinn, nach links herum]
    quantity:
      angle:
        say: ["{q}", "{q}", "um {q}", "um {q}", "um insgesamt {q}"]
      duration:
        say: ["{q} lang", "für {q}", "für {q}", "{q}", "während {q}"]
        with: {angle: ["in {q}", "in {q}", "innerhalb von {q}", "binnen {q}"]}
      angular_velocity:
        say: ["mit {q}", "mit {q}", "mit einer Geschwindigkeit von {q}", "mit einer Winkelgeschwindigkeit von {q}",
              "mit einer Drehrate von {q}", "mit einer Drehgeschwindigkeit von {q}", ", und halte dabei {q}",
              "mit konstant {q}"]
    value_verbs:
      is_clockwise:
        "true": [mach eine Rechtsdrehung, bieg rechts ab, dreh dich nach rechts, schwenk nach rechts,
                 dreh rechtsrum, drehen Sie sich nach rechts, mach eine Rechtskurve]
        "false": [mach eine Linksdrehung, bieg links ab, dreh dich nach links, schwenk nach links,
                  dreh linksrum, drehen Sie sich nach links, mach eine Linkskurve]
    # "{q}" is said as a modifier ("90-Grad"): the compound "eine 90-Grad-Drehung"
    nouns: ["mach eine {q}-Drehung", "mach eine {q}-Drehung", "führ eine {q}-Drehung aus",
            "vollführe eine {q}-Drehung", "mach eine {q}-Rotation", "mach eine {q}-Wende",
            "mach einen {q}-Schwenk", "führe einen {q}-Schwenk aus", "vollziehe eine {q}-Drehung",
            "absolviere eine {q}-Drehung", "leg eine {q}-Drehung hin", "führ eine {q}-Rotation durch",
            "machen Sie eine {q}-Drehung", "führen Sie eine {q}-Drehung durch"]
    manner: [langsam, schnell, vorsichtig, auf der Stelle, am Platz, an Ort und Stelle]
    idioms:
      - say: [dreh dich um, mach kehrt, mach eine Kehrtwende, mach eine Kehrtwendung, wende, dreh um,
              mach einen U-Turn, dreh dich einmal um, mach eine halbe Drehung, schau in die andere Richtung,
              dreh dich auf der Stelle um, drehen Sie sich um, kehrtmachen]
        set: {angle: "180 degrees"}
        then:
          move: {is_forward: {"true": [in die entgegengesetzte Richtung, in die andere Richtung, in Gegenrichtung,
                                       andersherum, "den Weg zurück, den du gekommen bist",
                                       "in die Richtung, aus der du gekommen bist"]}}
      - say: [dreh dich einmal im Kreis, mach eine volle Drehung, mach eine komplette Umdrehung,
              dreh dich einmal ganz herum, dreh eine volle Runde, mach eine ganze Drehung,
              dreh dich einmal um die eigene Achse, drehen Sie sich einmal im Kreis, mach einen vollen Kreis]
        set: {angle: "360 degrees"}
      - say: ["dreh dich {n} Mal im Kreis", "mach {n} volle Drehungen", "dreh {n} volle Runden",
              "dreh dich {n} Mal um die eigene Achse", "mach {n} komplette Umdrehungen",
              "dreh dich {n} Mal ganz herum", "vollführe {n} ganze Umdrehungen", "dreh dich {n} Mal rundherum",
              "drehen Sie sich {n} Mal im Kreis", "kreisel {n} Mal auf der Stelle"]
        set: {angle: "{n} circles"}

  go_to_goal:
    # "{location}" is the place with its article; its case follows the preposition before it
    # (zu + dative, in + accusative, or an accusative object: "steuere ... an")
    say: ["fahr zu {location}", "fahr zu {location}", "geh zu {location}", "navigiere zu {location}",
          "begib dich zu {location}", "mach dich auf den Weg zu {location}", "fahr in {location}",
          "beweg dich zu {location}", "komm zu {location}", "fahr rüber zu {location}",
          "steuere {location} an", "fahr {location} an", "kehr zurück zu {location}", "fahr zurück zu {location}",
          "komm zurück zu {location}", "ich brauche dich in {location}", "bring mich zu {location}",
          "finde den Weg zu {location}", "roll rüber zu {location}", "geh rüber zu {location}",
          "ab in {location}", "ab zu {location}", "nimm Kurs auf {location}", "such {location} auf",
          "ich will dich in {location} haben", "ich hätte dich gern in {location}", "sei in {location}",
          "erreiche {location}", "zu {location} fahren", "{location} ansteuern", "weiter zu {location}",
          "fahren Sie zu {location}", "begeben Sie sich zu {location}", "steuern Sie {location} an",
          "würdest du bitte zu {location} fahren", "kannst du zu {location} fahren",
          "könnten Sie bitte zu {location} fahren", "du sollst zu {location} fahren"]
    place: ["{name}"]
    # German names of the dock said without an article (see the report: German has no true
    # article-less form here; "nach Hause" is an idiom below)
    no_article: [Zuhause, Basis]
    idioms:
      - say: [fahr nach Hause, geh heim, kehr nach Hause zurück, komm nach Hause, fahr zurück nach Hause,
              ab nach Hause, fahr zurück an dein Dock, zurück zur Basis, dock dich an, fahr zum Aufladen,
              geh laden, komm heim, fahr heim, fahren Sie nach Hause, begib dich zu deinem Ladeplatz]
        set: {location: docking station}

phrasing:
  # prefixes take an imperative after them: "kannst du" / "ich will, dass du" would need the verb
  # at the end, so the polite frames close with a colon ("mach bitte Folgendes: ...")
  prefix: ["bitte ", "Roboter, ", "hey Roboter, ", "Roboter, bitte ", "okay Roboter, ", "jetzt ", "also, ",
           "so, ", "los, ", "hör zu, ", "pass auf, ", "sei so gut und ", "sei bitte so lieb und ",
           "mach bitte Folgendes: ", "kannst du bitte Folgendes machen: ", "ich hätte gern Folgendes: ",
           "hallo Roboter, ", "na los, ", "Achtung, ", "und jetzt ", "Auftrag: ", "Servus Roboter, ",
           "Moin Roboter, ", "bitte schön: "]
  suffix: [" bitte", " jetzt", ", danke", " für mich", ", vielen Dank", " sofort", " wenn du Zeit hast",
           ", danke schön", " gleich", ", wenn's geht", ", merci", ", wenn's dir nichts ausmacht"]
  joiners: [", dann ", " dann ", " und dann ", " und ", ", ", ". Dann ", ". Danach ", ", danach ", "; ",
            ", anschließend ", ". Anschließend ", " und danach ", ", und dann ", ". ", ", als Nächstes ",
            " und im Anschluss ", ", gleich danach "]
  first: ["zuerst ", "als Erstes ", "zunächst ", "erst mal ", "zu Beginn ", "zuallererst "]
  last: [", zum Schluss ", ". Zum Schluss ", " und zum Schluss ", ", schließlich ", ". Als Letztes ",
         " und zuletzt "]
  arrived: [". Dort angekommen, ", ", und dort angekommen ", ". Wenn du dort bist, ", ", und wenn du ankommst, ",
            ". Wenn du {place} erreichst, ", ". Sobald du {place} erreicht hast, ", ". Sobald du da bist, ",
            ". Am Ziel angekommen, "]
  ending: [halt an, bleib dort stehen, komm zum Stehen, halt, bleib da, steh still, "hör auf, dich zu bewegen",
           warte dort, komm vollständig zum Stillstand, halt still, bleib dort, erstarre, "bleib, wo du bist",
           ruh dich aus, bring dich zum Stehen, komm zum Halten, mach eine Vollbremsung, komm zum Stillstand,
           halt sofort an, stopp genau da, stopp sofort, brems ab, bleib stehen, stopp, halten Sie an,
           bleiben Sie stehen, bleib einfach da, beweg dich nicht mehr]
  # {a} and {b} are imperative clauses, kept whole: German "nachdem du ..." would need the verb
  # at the end, and there is no gerund ({a_ing} is not used)
  after: ["zuerst {a}, danach {b}", "{b}, aber vorher {a}", "{b}, aber zuerst {a}", "erst {a}, dann {b}",
          "{a}, und wenn du fertig bist, {b}", "{a}; sobald das erledigt ist, {b}", "{a}, und erst dann {b}",
          "{b} – vorher aber {a}", "{a}, und wenn das erledigt ist, {b}"]
  outside:
    - mach ein Foto
    - mach Pizza
    - gieß die Pflanzen
    - saug den Boden
    - hol meine Schlüssel
    - spiel etwas Musik
    - ruf meine Mutter an
    - back einen Kuchen
    - spül das Geschirr
    - füttere die Katze
    - schalt das Radio ein
    - dreh die Musik leiser
    - heb deinen Arm
    - flieg aufs Dach
    - steig die Treppe hoch
    - lass deine Lichter blinken
    - sag allen Hallo
    - zähl bis zehn
    - such mein Handy
    - miss die Temperatur
    - scann den Raum
    - hol mir eine Limo aus dem Kühlschrank
    - warte auf mich
    - filme das Wohnzimmer
    - sag mir, was du siehst
    - mach das Fenster zu
    - lad mein Handy auf
    - tanz ein bisschen
    - mal ein Quadrat auf den Boden
    - heb die Kiste hoch
    - schwebe 5 Sekunden lang
    - spring über das Kabel
    - schau hinter dich
    - wink mit deinem rechten Arm
    - zeig nach links
    - lass den Ballon hinter dir los
    - blink rechts
    - flieg 2 Meter hoch
    - steig 50 Zentimeter auf
    - fahr diagonal
    - folge einer gekrümmten Bahn
    - fahr 4 Sekunden lang Schlangenlinien
    - schwebe 3 Fuß nach oben
    - starte eine kleine Drohne
    - lass die Drohne auf deinem Rücken frei
    - setz eine Drohne hinter dir aus
    - lass eine Drohne von deinem Rücken abheben
    - öffne die Auswurfklappe
    - wirf das Paket hinter dir ab
    - piep zweimal
    - hup mal
    - lass deine Lichter dreimal aufblinken
    - lös den Alarm aus
    - piep dreimal
    - pfeif zweimal
    - fahr 10 Sekunden lang im Kreis
    - staub die Regale ab
    - räum die Spülmaschine aus
    - mach das Licht an
    - fahr in {absent}
    - besuch {absent}
    - schau in {absent}
    - geh in {absent}
  # not places of the world, so they carry their own article, in the accusative that "in" and
  # "besuch" take ("fahr in die Garage", "besuch den Keller")
  absent_places: [die Garage, den Garten, den Keller, den Hobbyraum, die Waschküche, den Flur, die Speisekammer,
                  den Abstellraum, das Gästezimmer, das Kinderzimmer, den Wintergarten, das Treppenhaus]
  # "{place}": any place of the world with its article; the world's are all die or das, so the accusative
  # after "in" is the nominative. Any place, so that no one place is learnt as a reason to do nothing
  nothing:
    - guten Morgen
    - Moin
    - Grüß Gott
    - Servus
    - Grüezi
    - wie geht's dir heute?
    - wie heißt du?
    - wie ist das Wetter draußen?
    - ich bin heute so müde
    - hörst du mir zu?
    - gut gemacht, Roboter
    - wer hat dich gebaut?
    - was kannst du alles?
    - kannst du mich hören?
    - wo ist das Badezimmer?
    - ist {place} sauber?
    - wie groß ist das Büro?
    - "{place} ist oben"
    - das war super, danke
    - vergiss es
    - warte
    - halt
    - stopp
    - bleib still
    - keine Bewegung
    - tu nichts
    - brich das ab
    - bleib, wo du bist
    - halte deine Position
    - was hast du gesagt?
    - ich gehe in {place}
    - mein Freund ist im Wohnzimmer
    - magst du Musik?
    - spiel ein Lied
    - sing Happy Birthday
    - mach ein Foto von mir
    - mach mir ein Butterbrot
    - erklär mir, wie du funktionierst
    - geh nirgendwohin
    - dreh dich noch nicht
    - fahr bitte nicht in {place}
    - geh nicht in {place}
    - nicht bewegen
    - schon gut
    - lass gut sein
    - guten Abend, wie war dein Tag?
  repeat: ["{n} Mal", "{n} Mal hintereinander", "{n} Mal nacheinander", "und das {n} Mal", "{n} Mal bitte",
           "insgesamt {n} Mal", "und mach das {n} Mal", "und wiederhol das {n} Mal"]
  again: [", und mach das noch mal", ". Mach es noch einmal", ", dann wiederhol das", ", und noch einmal",
          ". Wiederhole es", ", dann das Gleiche noch mal", " und dann noch einmal", ". Und gleich noch mal",
          ", und dann das Ganze noch einmal"]
  correction: ["nein warte, ", "ach nein, eigentlich ", "ich meine, ", "sorry, ", "vergiss das, ", "nein, lieber ",
               "hoppla, ich meinte ", "warte, nein, ", "Korrektur: ", "Entschuldigung, ich meinte ", "äh nein, ",
               "quatsch, ", "Moment, doch lieber ", "nee, "]
  fillers: [äh, ähm, öhm, also, hm, na ja, tja, sozusagen, quasi, irgendwie, mhm, weißt du, okay also, ne, gell]
  # "word|as written": homophones (final devoicing: Bad/bat, Rad/Rat, Grad/Grat) and recogniser slips
  misheard: ["vier|für", "für|vier", "grad|grat", "bad|bat", "rad|rat", "mal|mahl", "das|dass", "dass|das",
             "seit|seid", "wieder|wider", "stopp|stop", "meter|metern", "sekunden|sekunde", "zwei|zwo"]
  return_home: ["fahr zurück zu deinem Startpunkt", "kehr zu deinem Ausgangspunkt zurück",
                "fahr dorthin zurück, wo du losgefahren bist", "fahr zurück zum Start",
                "komm dorthin zurück, von wo du gestartet bist", "kehr an den Ort zurück, an dem du am Anfang warst",
                "fahr dahin zurück, wo du am Anfang warst", "zurück zum Startplatz",
                "fahren Sie zurück zum Ausgangspunkt", "ab zurück zum Start"]
  # "{place}" is the accusative object of the verb ("verlass die Küche")
  leave: ["verlass {place} und ", "verlassen Sie {place} und ", "sobald du {place} verlassen hast, ",
          "verlass {place}, dann ", "lass {place} hinter dir und ", "wenn du {place} verlassen hast, "]
