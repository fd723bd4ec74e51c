# French: how people say quantities (units.py reads this file; a language is data, no code).
# Units map each surface form to the English form it means (a key of units.DIMENSIONS), so the
# factors stay in one place. The model still writes canonical values; only what it may copy from
# the text ("trois mètres et demi", "0,5 mètre", "90 degrés") grows.
name: fr
decimal_comma: true            # "0,5 mètre"
plural_ending: s                # "metros": the generator makes number and unit agree
and_a_half: ["et demi", "et demie"]   # after the unit: "trois mètres et demi" = 3.5 m
contractions: {"à le ": "au ", "à les ": "aux ", "de le ": "du ", "de les ": "des ", "À le ": "Au "}   # "va à le salon" -> "va au salon"
fractions: {"demi": 0.5, "un demi": 0.5, "une demi": 0.5, "un demi-": 0.5, "une demi-": 0.5, "un quart": 0.25,
            "un quart de": 0.25}
units:
  length: {mètres: meters, mètre: meter, metres: meters, metre: meter, centimètres: centimeters,
           centimètre: centimeter, centimetres: centimeters, millimètres: millimeters, millimètre: millimeter,
           kilomètres: kilometers, kilomètre: kilometer, kilometres: kilometers, pieds: feet, pied: foot,
           pouces: inches, pouce: inch, miles: miles, mile: mile, pas: steps}
  angle: {degrés: degrees, degré: degree, degres: degrees, radians: radians, radian: radian, tours: turns,
          tour: turn, révolutions: revolutions, rotations: rotations, rotation: rotation}
  time: {secondes: seconds, seconde: second, sec: sec, minutes: minutes, minute: minute,
         millisecondes: milliseconds}
  speed: {"mètres par seconde": meters per second, "mètre par seconde": meter per second,
          "metres par seconde": meters per second, "centimètres par seconde": centimeters per second,
          "kilomètres par heure": kilometers per hour, "kilomètres-heure": kilometers per hour,
          "kilomètre par heure": kilometers per hour, "miles par heure": miles per hour}
  angular_speed: {"degrés par seconde": degrees per second, "degré par seconde": degree per second,
                  "radians par seconde": radians per second, "tours par minute": revolutions per minute,
                  "tours/minute": revolutions per minute}
  force: {newtons: newtons, newton: newton, "kilos de force": kilograms of force,
          "kilogrammes de force": kilograms of force, "kilogrammes-force": kilograms-force,
          kilogrammes: kilograms, kilos: kilograms, kilo: kilogram, "livres de force": pounds of force,
          livres: pounds, livre: pound}
numbers:    # spelled out, 0 to 100 (one list per language: no rule in code)
  "zéro": 0
  "un": 1
  "deux": 2
  "trois": 3
  "quatre": 4
  "cinq": 5
  "six": 6
  "sept": 7
  "huit": 8
  "neuf": 9
  "dix": 10
  "onze": 11
  "douze": 12
  "treize": 13
  "quatorze": 14
  "quinze": 15
  "seize": 16
  "dix-sept": 17
  "dix-huit": 18
  "dix-neuf": 19
  "une": 1
  "vingt": 20
  "vingt et un": 21
  "vingt et une": 21
  "vingt-deux": 22
  "vingt-trois": 23
  "vingt-quatre": 24
  "vingt-cinq": 25
  "vingt-six": 26
  "vingt-sept": 27
  "vingt-huit": 28
  "vingt-neuf": 29
  "trente": 30
  "trente et un": 31
  "trente et une": 31
  "trente-deux": 32
  "trente-trois": 33
  "trente-quatre": 34
  "trente-cinq": 35
  "trente-six": 36
  "trente-sept": 37
  "trente-huit": 38
  "trente-neuf": 39
  "quarante": 40
  "quarante et un": 41
  "quarante et une": 41
  "quarante-deux": 42
  "quarante-trois": 43
  "quarante-quatre": 44
  "quarante-cinq": 45
  "quarante-six": 46
  "quarante-sept": 47
  "quarante-huit": 48
  "quarante-neuf": 49
  "cinquante": 50
  "cinquante et un": 51
  "cinquante et une": 51
  "cinquante-deux": 52
  "cinquante-trois": 53
  "cinquante-quatre": 54
  "cinquante-cinq": 55
  "cinquante-six": 56
  "cinquante-sept": 57
  "cinquante-huit": 58
  "cinquante-neuf": 59
  "soixante": 60
  "soixante et un": 61
  "soixante et une": 61
  "soixante-deux": 62
  "soixante-trois": 63
  "soixante-quatre": 64
  "soixante-cinq": 65
  "soixante-six": 66
  "soixante-sept": 67
  "soixante-huit": 68
  "soixante-neuf": 69
  "soixante-dix": 70
  "soixante et onze": 71
  "soixante-douze": 72
  "soixante-treize": 73
  "soixante-quatorze": 74
  "soixante-quinze": 75
  "soixante-seize": 76
  "soixante-dix-sept": 77
  "soixante-dix-huit": 78
  "soixante-dix-neuf": 79
  "quatre-vingts": 80
  "quatre-vingt-un": 81
  "quatre-vingt-deux": 82
  "quatre-vingt-trois": 83
  "quatre-vingt-quatre": 84
  "quatre-vingt-cinq": 85
  "quatre-vingt-six": 86
  "quatre-vingt-sept": 87
  "quatre-vingt-huit": 88
  "quatre-vingt-neuf": 89
  "quatre-vingt-dix": 90
  "quatre-vingt-onze": 91
  "quatre-vingt-douze": 92
  "quatre-vingt-treize": 93
  "quatre-vingt-quatorze": 94
  "quatre-vingt-quinze": 95
  "quatre-vingt-seize": 96
  "quatre-vingt-dix-sept": 97
  "quatre-vingt-dix-huit": 98
  "quatre-vingt-dix-neuf": 99
  "cent": 100
