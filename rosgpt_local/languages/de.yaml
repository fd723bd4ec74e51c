# German: how people say quantities (units.py reads this file; a language is data, no code).
# Units map each surface form to the English form it means (a key of units.DIMENSIONS), so the
# factors stay in one place. Nouns are written capitalised, as German writes them; they are
# matched without regard to case. The model still writes canonical values; only what it may copy
# from the text ("zweieinhalb Meter", "0,5 Meter", "90 Grad") grows.
name: de
decimal_comma: true            # "0,5 Meter"
plural_ending: n                # "Sekunde" / "Sekunden"; "Meter" and "Grad", with no such pair, are both
# cases a number does not take ("in 5 Metern Entfernung"): read, never written by the generator
reader_only: [Metern, Meters, Zentimetern, Millimetern, Kilometern, Schritten, "Metern pro Sekunde",
              "Zentimetern pro Sekunde", "Kilometern pro Stunde", Stundenkilometern]
and_a_half: []                 # "zweieinhalb", "anderthalb": number words (below)
contractions: {"in das ": "ins ", "in dem ": "im ", "zu dem ": "zum ", "zu das ": "zum ", "zu der ": "zur ", "zu die ": "zur ",
               "an das ": "ans ", "an dem ": "am ", "von dem ": "vom ", "von das ": "vom "}   # "fahr in das Bad" -> "ins Bad"
fractions: {"halb": 0.5, "halbe": 0.5, "halben": 0.5, "einen halben": 0.5, "eine halbe": 0.5, "ein halber": 0.5,
            "einem halben": 0.5, "einer halben": 0.5, "anderthalb": 1.5, "eineinhalb": 1.5, "zweieinhalb": 2.5,
            "dreieinhalb": 3.5, "viereinhalb": 4.5, "fünfeinhalb": 5.5, "sechseinhalb": 6.5, "siebeneinhalb": 7.5,
            "achteinhalb": 8.5, "neuneinhalb": 9.5, "zehneinhalb": 10.5, "ein viertel": 0.25, "eine viertel": 0.25,
            "einer viertel": 0.25, "dreiviertel": 0.75}
units:
  length: {Meter: meters, Metern: meters, Meters: meters, Zentimeter: centimeters, Zentimetern: centimeters,
           Millimeter: millimeters, Millimetern: millimeters, Kilometer: kilometers, Kilometern: kilometers,
           Fuß: feet, Zoll: inches, Meilen: miles, Meile: mile, Schritte: steps, Schritten: steps, Schritt: step}
  angle: {Grad: degrees, Radiant: radians, Rad: radians, Umdrehungen: turns, Umdrehung: turn, Drehungen: turns,
          Drehung: turn, Runden: turns, Runde: turn}
  time: {Sekunden: seconds, Sekunde: second, Sek: sec, Minuten: minutes, Minute: minute, Min: min,
         Millisekunden: milliseconds}
  speed: {"Meter pro Sekunde": meters per second, "Metern pro Sekunde": meters per second,
          "Meter in der Sekunde": meters per second, "Zentimeter pro Sekunde": centimeters per second,
          "Zentimetern pro Sekunde": centimeters per second, "Kilometer pro Stunde": kilometers per hour,
          "Kilometern pro Stunde": kilometers per hour, Stundenkilometer: kilometers per hour,
          Stundenkilometern: kilometers per hour, "Meilen pro Stunde": miles per hour}
  angular_speed: {"Grad pro Sekunde": degrees per second, "Grad in der Sekunde": degrees per second,
                  "Radiant pro Sekunde": radians per second, "Umdrehungen pro Minute": revolutions per minute}
  force: {Newton: newtons, Kilonewton: kilonewtons, Kilopond: kilograms-force, Kilogramm: kilograms, Kilo: kilograms,
          Pfund: pounds}
numbers:    # spelled out, 0 to 100 (one list per language: no rule in code)
  "null": 0
  "eins": 1
  "zwei": 2
  "drei": 3
  "vier": 4
  "fünf": 5
  "sechs": 6
  "sieben": 7
  "acht": 8
  "neun": 9
  "zehn": 10
  "elf": 11
  "zwölf": 12
  "dreizehn": 13
  "vierzehn": 14
  "fünfzehn": 15
  "sechzehn": 16
  "siebzehn": 17
  "achtzehn": 18
  "neunzehn": 19
  "ein": 1
  "eine": 1
  "einen": 1
  "einem": 1
  "einer": 1
  "zwanzig": 20
  "einundzwanzig": 21
  "zweiundzwanzig": 22
  "dreiundzwanzig": 23
  "vierundzwanzig": 24
  "fünfundzwanzig": 25
  "sechsundzwanzig": 26
  "siebenundzwanzig": 27
  "achtundzwanzig": 28
  "neunundzwanzig": 29
  "dreißig": 30
  "einunddreißig": 31
  "zweiunddreißig": 32
  "dreiunddreißig": 33
  "vierunddreißig": 34
  "fünfunddreißig": 35
  "sechsunddreißig": 36
  "siebenunddreißig": 37
  "achtunddreißig": 38
  "neununddreißig": 39
  "vierzig": 40
  "einundvierzig": 41
  "zweiundvierzig": 42
  "dreiundvierzig": 43
  "vierundvierzig": 44
  "fünfundvierzig": 45
  "sechsundvierzig": 46
  "siebenundvierzig": 47
  "achtundvierzig": 48
  "neunundvierzig": 49
  "fünfzig": 50
  "einundfünfzig": 51
  "zweiundfünfzig": 52
  "dreiundfünfzig": 53
  "vierundfünfzig": 54
  "fünfundfünfzig": 55
  "sechsundfünfzig": 56
  "siebenundfünfzig": 57
  "achtundfünfzig": 58
  "neunundfünfzig": 59
  "sechzig": 60
  "einundsechzig": 61
  "zweiundsechzig": 62
  "dreiundsechzig": 63
  "vierundsechzig": 64
  "fünfundsechzig": 65
  "sechsundsechzig": 66
  "siebenundsechzig": 67
  "achtundsechzig": 68
  "neunundsechzig": 69
  "siebzig": 70
  "einundsiebzig": 71
  "zweiundsiebzig": 72
  "dreiundsiebzig": 73
  "vierundsiebzig": 74
  "fünfundsiebzig": 75
  "sechsundsiebzig": 76
  "siebenundsiebzig": 77
  "achtundsiebzig": 78
  "neunundsiebzig": 79
  "achtzig": 80
  "einundachtzig": 81
  "zweiundachtzig": 82
  "dreiundachtzig": 83
  "vierundachtzig": 84
  "fünfundachtzig": 85
  "sechsundachtzig": 86
  "siebenundachtzig": 87
  "achtundachtzig": 88
  "neunundachtzig": 89
  "neunzig": 90
  "einundneunzig": 91
  "zweiundneunzig": 92
  "dreiundneunzig": 93
  "vierundneunzig": 94
  "fünfundneunzig": 95
  "sechsundneunzig": 96
  "siebenundneunzig": 97
  "achtundneunzig": 98
  "neunundneunzig": 99
  "hundert": 100
  "einhundert": 100
