# Spanish phrasing of the UAV (ontology/languages.py): how people say its commands in Spanish.
# Templates only: the generator fills in Spanish number words and units (rosgpt_local/languages/es.yaml)
# and the coordinates. Canonical values (the keys of `words`, the values a slot may take) stay the
# ontology's English ones; only the words are Spanish. Informal (tú), formal (usted) and infinitive
# forms are mixed, and regional variants (Spain, Latin America).
language: es
actions:
  navigate_to_point:
    say: ["vuela a {coordinates}", "vuela hasta {coordinates}", "navega hasta {coordinates}", "ve al punto {coordinates}",
          "dirígete a las coordenadas {coordinates}", "desplázate hasta {coordinates}", "vuela al waypoint {coordinates}",
          "vuela al punto de ruta {coordinates}", "navega hasta la ubicación {coordinates}",
          "viaja a las coordenadas {coordinates}", "colócate en la posición {coordinates}", "alcanza el punto {coordinates}",
          "llega hasta {coordinates}", "pon rumbo a {coordinates}", "fija rumbo a {coordinates}",
          "vuela hasta el punto situado en {coordinates}", "ve a las coordenadas {coordinates}", "diríjase a {coordinates}",
          "vuele hasta el punto {coordinates}", "volar a las coordenadas {coordinates}", "ir al punto {coordinates}",
          "acude al punto {coordinates}"]

  fly:
    say:
      - "vuela {direction:north|south|east|west|forward|backward|left|right}[ a {speed}] durante {duration}"
      - "vuela {direction:north|south|east|west|forward|backward|left|right} durante {duration}[ a {speed}]"
      - "dirígete {direction:north|south|east|west} durante {duration}[ a {speed}]"
      - "vuela {direction:north|south|east|west|forward|backward|left|right}[ a {speed}]"
      - "muévete {direction:forward|backward|left|right} durante {duration}"
      - "desplázate {direction:north|south|east|west} a una velocidad de {speed}[ durante {duration}]"
      - "avanza {direction:north|south|east|west|forward}[ a {speed}] durante {duration}"
      - "vuela {direction:north|south|east|west|forward} a una altitud de {altitude}[ a {speed}][ durante {duration}]"
      - "vuela {direction:north|south|east|west|forward|backward|left|right} a {speed}[ durante {duration}]"
      - "mantén una altitud de {altitude} y vuela {direction:north|south|east|west|forward} durante {duration}"
      - "vuela a {speed} {direction:north|south|east|west|forward|backward}[ durante {duration}]"
      - "ve {direction:north|south|east|west|forward|backward|left|right} durante {duration}"
      - "desplázate {direction:left|right} durante {duration}"
      - "vuela durante {duration}[ a {speed}]"
      - "vuela a {speed} durante {duration}"
      - "sigue volando durante {duration}"
      - "asciende hasta {altitude}{direction=up}[ a {speed}]"
      - "sube hasta {altitude}{direction=up}"
      - "elévate hasta una altitud de {altitude}{direction=up}"
      - "sube a {altitude}{direction=up}[ a {speed}]"
      - "asciende a una altitud de {altitude}{direction=up}[ a razón de {speed}]"
      - "sube hasta una altura de {altitude}{direction=up}"
      - "aumenta tu altitud hasta {altitude}{direction=up}"
      - "gana altura hasta alcanzar {altitude}{direction=up}"
      - "despega y sube hasta {altitude}{direction=up}"
      - "haz un ascenso vertical hasta {altitude}{direction=up}[ a {speed}]"
      - "toma altura hasta {altitude}{direction=up}"
      - "desciende hasta {altitude}{direction=down}[ a {speed}]"
      - "desciende a una altitud de {altitude}{direction=down}"
      - "baja tu altitud a {altitude}{direction=down}"
      - "baja a {altitude}{direction=down}"
      - "baja hasta {altitude}{direction=down}[ a {speed}]"
      - "reduce tu altitud hasta {altitude}{direction=down}"
      - "pierde altura hasta {altitude}{direction=down}"
      - "sube[ a {speed}] durante {duration}{direction=up}"
      - "asciende durante {duration}{direction=up}[ a {speed}]"
      - "ve subiendo durante {duration}{direction=up}"
      - "desciende[ a {speed}] durante {duration}{direction=down}"
      - "baja durante {duration}{direction=down}"
      - "vuela {direction:up|down} durante {duration}[ a {speed}]"
      - "vuela {direction:up|down} hasta {altitude}"
      - "asciende a {speed} hasta llegar a {altitude}{direction=up}"
      - "sigue subiendo a {speed} hasta alcanzar {altitude}{direction=up}"
      - "vuela {direction:north|south|east|west|forward|backward|left|right} {distance}[ a {speed}]"
      - "vuela {direction:north|south|east|west|forward|backward|left|right} una distancia de {distance}[ a {speed}]"
      - "vuela {direction:north|south|east|west|forward|backward} un total de {distance}[ a {speed}]"
      - "vuela {distance} {direction:north|south|east|west|forward|backward|left|right}[ a {speed}]"
      - "desplázate {direction:north|south|east|west|forward} a lo largo de {distance}[ yendo a {speed}]"
      - "recorre {distance} {direction:north|south|east|west|forward}[ a {speed}]"
      - "recorre {distance} avanzando {direction:north|south|east|west|forward}[ a {speed}]"
      - "ve {direction:north|south|east|west|forward|backward|left|right} {distance}"
      - "muévete {direction:forward|backward|left|right} {distance}[ a {speed}]"
      - "avanza {direction:north|south|east|west} {distance}[ a {speed}]"
      - "vuela[ a {speed}] una distancia de {distance}"
      - "vuela {direction:forward} a {speed} hasta haber recorrido {distance}"
      - "sigue {direction:forward} durante {distance}[, manteniendo {speed}]"
      - "vuele {direction:north|south|east|west|forward|backward|left|right} durante {duration}[ a {speed}]"
      - "volar {direction:north|south|east|west|forward|backward|left|right} durante {duration}"
      - "suba hasta {altitude}{direction=up}"
      - "descienda hasta {altitude}{direction=down}[ a {speed}]"
      - "subir a {altitude}{direction=up}"
      - "echa a volar {direction:north|south|east|west|forward} durante {duration}"
    words:
      direction:
        forward: [hacia delante, hacia adelante, adelante, recto, todo recto, de frente]
        backward: [hacia atrás, para atrás, atrás, en reversa]
        left: [a la izquierda, hacia la izquierda, hacia tu izquierda, de lado hacia la izquierda,
               lateralmente hacia la izquierda]
        right: [a la derecha, hacia la derecha, hacia tu derecha, de lado hacia la derecha,
                lateralmente hacia la derecha]
        north: [al norte, hacia el norte, rumbo norte, en dirección norte, rumbo al norte]
        south: [al sur, hacia el sur, rumbo sur, en dirección sur, rumbo al sur]
        east: [al este, hacia el este, rumbo este, en dirección este, hacia levante]
        west: [al oeste, hacia el oeste, rumbo oeste, en dirección oeste, hacia poniente]
        up: [hacia arriba, arriba, para arriba, en vertical hacia arriba, recto hacia arriba]
        down: [hacia abajo, abajo, para abajo, en vertical hacia abajo, recto hacia abajo]
    quantity:
      speed: {}
      altitude: {}
      # after the template's own "durante": "durante los próximos 20 minutos", "durante un periodo de 2 minutos"
      duration: {slot: ["{q}", "{q}", "{q}", "los próximos {q}", "un periodo de {q}", "un total de {q}",
                        "un lapso de {q}"]}
      distance: {}

  hover:
    say:
      - "mantente en el aire durante {duration}"
      - "quédate en estacionario durante {duration}"
      - "mantén la posición durante {duration}"
      - "permanece en el aire durante {duration}"
      - "mantente en vuelo estacionario[ a {altitude}] durante {duration}"
      - "mantente en estacionario a {altitude}"
      - "haz un vuelo estacionario a una altitud de {altitude}[ durante {duration}]"
      - "mantén tu posición durante {duration}"
      - "quédate donde estás durante {duration}"
      - "permanece inmóvil durante {duration}"
      - "quédate en el aire"
      - "mantén la posición"
      - "mantente en estacionario"
      - "sigue en estacionario a {altitude} durante {duration}"
      - "quédate suspendido en un punto durante {duration}"
      - "espera en el aire durante {duration}"
      - "luego espera ahí arriba durante {duration}"
      - "quédate ahí durante {duration}"
      - "quédate quieto durante {duration}"
      - "quédate flotando ahí durante {duration}"
      - "mantente quieto a esa altura durante {duration}"
      - "no te muevas durante {duration}"
      - "flota en el sitio durante {duration}"
      - "quédate flotando[ a {altitude}] durante {duration}"
      - "mantén el vuelo estacionario durante {duration}"
      - "espere en el aire durante {duration}"
      - "permanezca en estacionario[ a {altitude}]"
      - "mantenerse en el aire durante {duration}"
      - "haz estacionario durante {duration}"
    quantity:
      duration: {slot: ["{q}", "{q}", "{q}", "los próximos {q}", "un periodo de {q}", "un total de {q}",
                        "un lapso de {q}"]}
      altitude: {}

  rotate:
    say:
      - "gira {is_clockwise} {angle}[ a {angular_velocity}]"
      - "rota {is_clockwise} {angle} a una velocidad angular de {angular_velocity}"
      - "gira {is_clockwise} {angle}"
      - "haz una guiñada {is_clockwise} de {angle}[ a {angular_velocity}]"
      - "rota {angle} {is_clockwise}[ a {angular_velocity}]"
      - "gira {is_clockwise}"
      - "voltea {is_clockwise} {angle}"
      - "gira {is_clockwise} {angle} con una velocidad angular de {angular_velocity}"
      - "haz un giro de {angle} {is_clockwise}"
      - "gira {angle}"
      - "rota {is_clockwise}"
      - "pivota {is_clockwise}"
      - "gira sobre tu eje {angle} {is_clockwise}"
      - "rota sobre ti mismo {is_clockwise}[ {angle}]"
      - "gire {is_clockwise} {angle}"
      - "girar {angle} {is_clockwise}[ a {angular_velocity}]"
    words:
      is_clockwise:
        "true": [a la derecha, hacia la derecha, en sentido horario, en el sentido de las agujas del reloj]
        "false": [a la izquierda, hacia la izquierda, en sentido antihorario, en sentido contrario a las agujas del reloj]
    quantity:
      angle: {}
      angular_velocity: {}

  land:
    say: ["aterriza", "aterriza ya", "aterriza ahora", "toma tierra", "pósate", "aterriza en la zona de aterrizaje",
          "aterriza en {location}", "toma tierra en {location}", "aterriza en el punto {location}", "baja y aterriza",
          "aterriza con cuidado", "aterriza en la plataforma de aterrizaje", "haz un aterrizaje",
          "aterriza en las coordenadas {location}", "vuelve a tierra", "realiza el aterrizaje", "aterrice",
          "aterrizar", "desciende y aterriza", "pósate en {location}", "aterriza de forma segura",
          "aterrice en las coordenadas {location}"]

phrasing:
  # Interjections and vocatives only: "puedes ..." / "quiero que ..." would need the clause's verb in
  # the infinitive or the subjunctive, which a prefix cannot change.
  prefix: ["por favor, ", "dron, ", "oye dron, ", "oye, dron, ", "dron, por favor, ", "ahora ", "vale, ", "venga, ",
           "bueno, ", "a ver, dron, ", "ok dron, ", "atención, dron, "]
  suffix: [" por favor", ", por favor", " ahora", ", gracias", " ya", " de inmediato", " enseguida"]
  joiners: [", luego ", " y luego ", " y ", ", ", ". Luego ", ". Después, ", "; ", ", a continuación ", " y después ",
            ". A continuación, "]
  first: ["primero ", "primero, ", "para empezar, ", "antes que nada, "]
  last: [", finalmente ", ". Finalmente, ", " y finalmente ", ", por último ", ". Por último, "]
  # No {a_ing}: a Spanish gerund/infinitive of the clause is no template's to make.
  after: ["{a} y, cuando termines, {b}", "{b}, pero antes {a}", "{a} y, una vez hecho, {b}",
          "{a}, y solo entonces {b}", "{b}, pero primero {a}"]
  outside:
    - haz fotos aéreas
    - graba un vídeo de la zona
    - suelta la carga
    - vuela en círculo
    - haz un tonel
    - haz un looping
    - rastrea la zona en busca de personas
    - vuela en zigzag
    - inspecciona el puente
    - fumiga el campo
    - cuenta las vacas
    - enciende la cámara
    - haz parpadear las luces
    - entrega el paquete
    - empieza a grabar
    - busca supervivientes
    - haz un mapa de la zona
    - haz loopings durante {time}
    - haz toneles durante {time}
    - vuela en círculos durante {time}
    - dibuja un ocho en el cielo durante 30 segundos
    - haz acrobacias durante un minuto
    - zigzaguea a izquierda y derecha durante {time}
    - da dos vueltas alrededor del edificio
    - orbita la torre a {length}
    - haz una foto cada {time}
    - graba vídeo durante {time}
    - suelta un marcador cada {length}
    - filma el río durante {time} a {speed}
    - sobrevuela el lago en espiral
    - enciende el foco
    - transmite en directo
    - haz una termografía del tejado
    - rocía el cultivo durante {time}
  nothing:
    - ¿a qué altura puedes volar?
    - buenos días
    - ¿hace viento hoy?
    - buen vuelo
    - ¿dónde estás?
    - ¿me oyes?
    - gracias, ha ido genial
    - hola, dron
    - ¿cuánto tiempo aguantas volando?
    - ¿qué tal el vuelo?
    - ¿cuánto pesas?
  repeat: ["{n} veces", "{n} veces seguidas", "{n} veces en total", "y hazlo {n} veces", "{n} veces, por favor",
           "{n} veces de seguido", "hazlo {n} veces"]
  again: [", y hazlo otra vez", ". Hazlo otra vez", ", luego repítelo", ", y una vez más", ". Repítelo",
          ", luego haz lo mismo otra vez", " y después una vez más", " y vuelve a hacerlo"]
  correction: ["no, espera, ", "mejor dicho, ", "quiero decir, ", "perdón, ", "olvida eso, ", "no, mejor ",
               "uy, quería decir ", "espera, no, ", "corrijo, ", "perdona, quería decir ", "digo, ", "rectifico, "]
  # No "este" (a Latin American filler): it is also the direction east.
  fillers: [eh, em, ehm, mmm, o sea, pues, bueno, a ver, vale, tipo, sabes, mira]
  misheard: ["a|ha", "ha|a", "hasta|asta", "cuatro|cuarto", "cuarto|cuatro", "cien|sien", "vez|ves", "veces|beses",
             "hecho|echo", "ahí|hay", "gira|jira", "vuela|vuelva", "oeste|o este", "sí|si", "más|mas",
             "hacia|hacía", "está|esta"]
