# Spanish: how people say quantities (units.py reads this file; a language is data, no code).
# Units map each surface form to the English form it means (a key of units.DIMENSIONS), so the
# factors stay in one place. The model still writes canonical values; only what it may copy from
# the text ("tres metros y medio", "0,5 metros", "90 grados") grows.
name: es
decimal_comma: true            # "0,5 metros"
plural_ending: s                # "metros": the generator makes number and unit agree
and_a_half: ["y medio", "y media"]   # after the unit: "tres metros y medio" = 3.5 m
contractions: {"a el ": "al ", "de el ": "del ", "A el ": "Al ", "De el ": "Del "}   # "ve a el baño" -> "ve al baño"
fractions: {"medio": 0.5, "media": 0.5, "un medio": 0.5, "un cuarto": 0.25, "un cuarto de": 0.25}
units:
  length: {metros: meters, metro: meter, centímetros: centimeters, centimetros: centimeters, centímetro: centimeter,
           centimetro: centimeter, milímetros: millimeters, milimetros: millimeters, milímetro: millimeter,
           kilómetros: kilometers, kilometros: kilometers, kilómetro: kilometer, kilometro: kilometer,
           pies: feet, pie: foot, pulgadas: inches, pulgada: inch, yardas: yards, yarda: yard, millas: miles,
           milla: mile, pasos: steps, paso: step}
  angle: {grados: degrees, grado: degree, radianes: radians, radián: radian, radian: radian, vueltas: turns,
          vuelta: turn, revoluciones: revolutions, revolución: revolution, rotaciones: rotations}
  time: {segundos: seconds, segundo: second, seg: sec, minutos: minutes, minuto: minute,
         milisegundos: milliseconds}
  speed: {"metros por segundo": meters per second, "metro por segundo": meter per second,
          "centímetros por segundo": centimeters per second, "centimetros por segundo": centimeters per second,
          "kilómetros por hora": kilometers per hour, "kilometros por hora": kilometers per hour,
          "kilómetros/hora": km/h, "millas por hora": miles per hour, "pies por segundo": feet per second}
  angular_speed: {"grados por segundo": degrees per second, "grado por segundo": degree per second,
                  "radianes por segundo": radians per second, "revoluciones por minuto": revolutions per minute}
  force: {newtons: newtons, newton: newton, "kilos de fuerza": kilograms of force,
          "kilogramos de fuerza": kilograms of force, "kilogramos-fuerza": kilograms-force,
          kilogramos: kilograms, kilos: kilograms, kilo: kilogram, "libras de fuerza": pounds of force,
          libras: pounds, libra: pound}
numbers:    # spelled out, 0 to 100 (one list per language: no rule in code)
  "cero": 0
  "uno": 1
  "dos": 2
  "tres": 3
  "cuatro": 4
  "cinco": 5
  "seis": 6
  "siete": 7
  "ocho": 8
  "nueve": 9
  "diez": 10
  "once": 11
  "doce": 12
  "trece": 13
  "catorce": 14
  "quince": 15
  "dieciséis": 16
  "diecisiete": 17
  "dieciocho": 18
  "diecinueve": 19
  "veinte": 20
  "veintiuno": 21
  "veintidós": 22
  "veintitrés": 23
  "veinticuatro": 24
  "veinticinco": 25
  "veintiséis": 26
  "veintisiete": 27
  "veintiocho": 28
  "veintinueve": 29
  "un": 1
  "una": 1
  "veintiún": 21
  "veintiuna": 21
  "dieciseis": 16
  "veintidos": 22
  "veintitres": 23
  "veintiseis": 26
  "treinta": 30
  "treinta y uno": 31
  "treinta y un": 31
  "treinta y una": 31
  "treinta y dos": 32
  "treinta y tres": 33
  "treinta y cuatro": 34
  "treinta y cinco": 35
  "treinta y seis": 36
  "treinta y siete": 37
  "treinta y ocho": 38
  "treinta y nueve": 39
  "cuarenta": 40
  "cuarenta y uno": 41
  "cuarenta y un": 41
  "cuarenta y una": 41
  "cuarenta y dos": 42
  "cuarenta y tres": 43
  "cuarenta y cuatro": 44
  "cuarenta y cinco": 45
  "cuarenta y seis": 46
  "cuarenta y siete": 47
  "cuarenta y ocho": 48
  "cuarenta y nueve": 49
  "cincuenta": 50
  "cincuenta y uno": 51
  "cincuenta y un": 51
  "cincuenta y una": 51
  "cincuenta y dos": 52
  "cincuenta y tres": 53
  "cincuenta y cuatro": 54
  "cincuenta y cinco": 55
  "cincuenta y seis": 56
  "cincuenta y siete": 57
  "cincuenta y ocho": 58
  "cincuenta y nueve": 59
  "sesenta": 60
  "sesenta y uno": 61
  "sesenta y un": 61
  "sesenta y una": 61
  "sesenta y dos": 62
  "sesenta y tres": 63
  "sesenta y cuatro": 64
  "sesenta y cinco": 65
  "sesenta y seis": 66
  "sesenta y siete": 67
  "sesenta y ocho": 68
  "sesenta y nueve": 69
  "setenta": 70
  "setenta y uno": 71
  "setenta y un": 71
  "setenta y una": 71
  "setenta y dos": 72
  "setenta y tres": 73
  "setenta y cuatro": 74
  "setenta y cinco": 75
  "setenta y seis": 76
  "setenta y siete": 77
  "setenta y ocho": 78
  "setenta y nueve": 79
  "ochenta": 80
  "ochenta y uno": 81
  "ochenta y un": 81
  "ochenta y una": 81
  "ochenta y dos": 82
  "ochenta y tres": 83
  "ochenta y cuatro": 84
  "ochenta y cinco": 85
  "ochenta y seis": 86
  "ochenta y siete": 87
  "ochenta y ocho": 88
  "ochenta y nueve": 89
  "noventa": 90
  "noventa y uno": 91
  "noventa y un": 91
  "noventa y una": 91
  "noventa y dos": 92
  "noventa y tres": 93
  "noventa y cuatro": 94
  "noventa y cinco": 95
  "noventa y seis": 96
  "noventa y siete": 97
  "noventa y ocho": 98
  "noventa y nueve": 99
  "cien": 100
