# Spanish phrasing of the robotic arm (ontology/languages.py): how people say its commands in Spanish.
# Templates only: the generator fills in Spanish number words and units (rosgpt_local/languages/es.yaml).
# Canonical values (the keys of `words`, the values a slot may take) stay the ontology's English
# ones; only the words are Spanish. Informal (tú), formal (usted) and infinitive forms are mixed.
#
# Gender: the joints' Spanish words are masculine for shoulder and elbow (hombro, codo) and feminine
# for base, wrist and gripper (base/cintura, muñeca/mano, pinza/garra), so each template that says
# a joint with its article names the values of one gender: "el {joint_name:shoulder|elbow}",
# "la {joint_name:base|wrist|gripper}" (and writes "del"/"al" itself).
language: es
actions:
  move_joint:
    say:
      - "gira la articulación del {joint_name:shoulder|elbow} {direction:clockwise|counterclockwise} {angle}[ a {speed}]"
      - "gira la articulación de la {joint_name:base|wrist|gripper} {direction:clockwise|counterclockwise} {angle}[ a {speed}]"
      - "rota la articulación del {joint_name:shoulder|elbow} {angle} {direction:clockwise|counterclockwise}[ a {speed}]"
      - "rota la articulación de la {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise}[ a {speed}]"
      - "gira el {joint_name:shoulder|elbow} {direction:clockwise|counterclockwise} {angle}"
      - "gira la {joint_name:base|wrist|gripper} {direction:clockwise|counterclockwise} {angle}"
      - "gira la articulación del {joint_name:shoulder|elbow} {angle} {direction:clockwise|counterclockwise}[ a una velocidad de {speed}]"
      - "gira la articulación de la {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise}[ a una velocidad de {speed}]"
      - "tuerce la {joint_name:wrist|base} {direction:clockwise|counterclockwise} {angle}"
      - "haz girar la {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise}"
      - "rota el {joint_name:shoulder|elbow} {direction:clockwise|counterclockwise}[ a {speed}]"
      - "rota la {joint_name:base|wrist|gripper} {direction:clockwise|counterclockwise}[ a {speed}]"
      - "sube el {joint_name:shoulder|elbow} {angle}{direction=up}[ a {speed}]"
      - "sube la {joint_name:wrist} {angle}{direction=up}[ a {speed}]"
      - "levanta el {joint_name:shoulder|elbow} {angle}{direction=up}"
      - "levanta la {joint_name:wrist} {angle}{direction=up}"
      - "baja el {joint_name:shoulder|elbow} {angle}{direction=down}[ a {speed}]"
      - "baja la {joint_name:wrist} {angle}{direction=down}[ a {speed}]"
      - "deja caer el {joint_name:shoulder|elbow} {angle}{direction=down}"
      - "mueve la articulación del {joint_name:shoulder|elbow} {direction:up|down} {angle}[ a {speed}]"
      - "mueve la articulación de la {joint_name:base|wrist|gripper} {direction:up|down} {angle}[ a {speed}]"
      - "mueve el {joint_name:shoulder|elbow} {direction} {angle}[ a {speed}]"
      - "mueve la {joint_name:base|wrist|gripper} {direction} {angle}[ a {speed}]"
      - "flexiona el {joint_name:elbow} {direction:up|down} {angle}"
      - "flexiona la {joint_name:wrist} {direction:up|down} {angle}"
      - "inclina la {joint_name:wrist} {direction:up|down} {angle}"
      - "inclina el {joint_name:shoulder} {direction:up|down} {angle}"
      - "haz pivotar el {joint_name:shoulder} {direction:clockwise|counterclockwise} {angle}[ a {speed}]"
      - "haz pivotar la {joint_name:base} {direction:clockwise|counterclockwise} {angle}[ a {speed}]"
      - "mueve la articulación del {joint_name:shoulder|elbow} {angle} a {speed} {direction}"
      - "mueve la articulación de la {joint_name:base|wrist|gripper} {angle} a {speed} {direction}"
      - "gira la articulación del {joint_name:shoulder|elbow} {angle}[ a {speed}]"
      - "gira la articulación de la {joint_name:base|wrist|gripper} {angle}[ a {speed}]"
      - "mueve el {joint_name:shoulder|elbow} {angle}"
      - "mueve la {joint_name:base|wrist|gripper} {angle}"
      - "gira el {joint_name:shoulder|elbow} {direction:clockwise|counterclockwise} {angle} en {duration}"
      - "gira la {joint_name:base|wrist|gripper} {direction:clockwise|counterclockwise} {angle} en {duration}"
      - "tómate {duration} para girar el {joint_name:shoulder} {angle} {direction:clockwise|counterclockwise}"
      - "tómate {duration} para girar la {joint_name:base} {angle} {direction:clockwise|counterclockwise}"
      - "lleva el {joint_name:shoulder|elbow} {direction:up|down} {angle} en {duration}"
      - "lleva la {joint_name:wrist} {direction:up|down} {angle} en {duration}"
      - "gire la articulación de la {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise}"
      - "girar el {joint_name:shoulder|elbow} {angle} {direction:clockwise|counterclockwise}[ a {speed}]"
      - "levante el {joint_name:shoulder|elbow} {angle}{direction=up}"
    say_own:
      - "gira la articulación del {joint_name:shoulder|elbow} {direction:clockwise|counterclockwise} {angle} en un plazo de {duration}"
      - "gira la {joint_name:base|wrist|gripper} {angle} {direction:clockwise|counterclockwise} en un plazo de {duration}"
      - "dale al {joint_name:shoulder|elbow} un giro de {angle} {direction:clockwise|counterclockwise} que dure {duration}"
      - "dale a la {joint_name:base|wrist|gripper} un giro de {angle} {direction:clockwise|counterclockwise} que dure {duration}"
    words:
      joint_name:
        base: [base, cintura]
        shoulder: [hombro]
        elbow: [codo]
        wrist: [muñeca, mano]
        gripper: [pinza, garra]
      direction:
        clockwise: [en sentido horario, a la derecha, hacia la derecha, en el sentido de las agujas del reloj]
        counterclockwise: [en sentido antihorario, a la izquierda, hacia la izquierda,
                           en sentido contrario a las agujas del reloj, en sentido contrahorario]
        up: [hacia arriba, arriba, para arriba]
        down: [hacia abajo, abajo, para abajo]
    quantity:
      angle: {}
      speed: {}
      duration: {}

  extend_arm:
    say:
      - "extiende el brazo {extension_length}[ a {speed}]"
      - "extiende el brazo {extension_length}"
      - "estira el brazo {extension_length}"
      - "estira el brazo {extension_length}[ a una velocidad de {speed}]"
      - "extiéndete {extension_length}[ a {speed}]"
      - "saca el brazo {extension_length}"
      - "prolonga el brazo {extension_length}"
      - "extiende el brazo"
      - "extiende el brazo a {speed}"
      - "estírate hacia delante {extension_length}[ a {speed}]"
      - "desliza el antebrazo hacia fuera {extension_length}"
      - "saca el brazo {extension_length} en {duration}"
      - "tómate {duration} para extender el brazo {extension_length}"
      - "estira el brazo"
      - "extienda el brazo {extension_length}"
      - "extender el brazo {extension_length}[ a {speed}]"
      - "avanza el brazo {extension_length}[ a {speed}]"
    say_own:
      - "despliega el brazo {extension_length}[ a {speed}]"
      - "alarga el brazo {extension_length}"
      - "haz el brazo {extension_length} más largo"
      - "amplía tu alcance {extension_length}"
      - "aumenta tu alcance en {extension_length}"
      - "extiéndete {extension_length} en un plazo de {duration}"
      - "estira el brazo {extension_length} en {duration}"
    quantity:
      extension_length: {}
      speed: {}
      duration: {}

  grip_object:
    say:
      - "agarra el objeto con una fuerza de {force}[ durante {duration}]"
      - "coge el objeto con {force}"
      - "cierra la pinza con {force}[ durante {duration}]"
      - "sujeta el objeto"
      - "sujeta el objeto con una fuerza de {force}"
      - "agarra el objeto[ durante {duration}]"
      - "aplica una fuerza de agarre de {force}"
      - "sostén el objeto con {force} durante {duration}"
      - "recoge el objeto con una fuerza de {force}"
      - "levanta el objeto con una fuerza de {force}"
      - "usa una fuerza de {force} para sujetar el objeto"
      - "aprieta el objeto con {force}"
      - "agárralo con {force}[ durante {duration}]"
      - "cierra la pinza"
      - "presiona el objeto con {force}"
      - "toma la pieza con una fuerza de {force}"
      - "agárralo"
      - "cógelo"
      - "levántalo usando {force}"
      - "aplica {force} para coger el objeto"
      - "cierra la garra"
      - "cierra la pinza del todo"
      - "agarre el objeto con {force}"
      - "agarrar la pieza con una fuerza de {force}[ durante {duration}]"
      - "toma el objeto con {force}"
      - "pilla el objeto"
      - "sujeta la pieza durante {duration}"
    say_own:
      - "usa {force} para levantar la pieza"
      - "levántala usando {force}"
      - "súbela con {force}"
    quantity:
      force: {}
      # after the template's own "durante": "durante un periodo de 10 segundos"
      duration: {slot: ["{q}", "{q}", "{q}", "un periodo de {q}", "un lapso de {q}", "un total de {q}",
                        "un tiempo de {q}", "{q} en total"]}

  release_grip:
    say: ["suelta el objeto", "suéltalo", "abre la pinza", "afloja el agarre", "deja caer el objeto", "suelta",
          "suelta la pieza", "abre la garra", "libera el objeto", "deja el objeto y suéltalo", "abre la mano",
          "deja de agarrar el objeto", "suelte el objeto", "soltar el objeto", "libéralo", "afloja la pinza",
          "déjalo ir"]

  set_orientation:
    say:
      - "pon la pinza {orientation}"
      - "gira la pinza hasta dejarla {orientation}"
      - "orienta el efector final {orientation}"
      - "deja la pinza {orientation}"
      - "coloca la herramienta {orientation:upright|horizontal|inverted}"
      - "orienta la pinza {orientation:upright|downward}"
      - "cambia la orientación de la pinza y déjala {orientation}"
      - "rota el efector final hasta dejarlo {orientation:upright|horizontal|inverted}"
      - "mantén la herramienta {orientation}"
      - "ponte {orientation}"
      - "coloca el efector final {orientation}"
      - "sitúa la pinza {orientation}"
      - "ponga la pinza {orientation}"
      - "orientar la herramienta {orientation}"
    # Adverbial phrases, which agree with no noun (la pinza, el efector final, la herramienta).
    words:
      orientation:
        upright: [en vertical, en posición vertical, apuntando hacia arriba, mirando hacia arriba]
        horizontal: [en horizontal, en posición horizontal, a nivel]
        downward: [hacia abajo, apuntando hacia abajo, mirando hacia abajo]
        inverted: [boca abajo, al revés, del revés, en posición invertida]

phrasing:
  # Interjections and vocatives only: "puedes ..." / "quiero que ..." would need the clause's verb in
  # the infinitive or the subjunctive, which a prefix cannot change.
  prefix: ["por favor, ", "brazo, ", "robot, ", "oye, brazo, ", "ahora ", "vale, ", "venga, ", "a ver, ", "bien, ",
           "robot, por favor, "]
  suffix: [" por favor", ", por favor", " ahora", ", gracias", " con cuidado", " ya"]
  joiners: [", luego ", " y luego ", " y ", ", ", ". Luego ", ". Después, ", "; ", ", a continuación ", " y después ",
            ". A continuación, "]
  first: ["primero ", "primero, ", "para empezar, ", "antes que nada, "]
  last: [", finalmente ", ". Finalmente, ", " y finalmente ", ", por último ", ". Por último, "]
  # No {a_ing}: a Spanish gerund/infinitive of the clause is no template's to make.
  after: ["{a} y, cuando termines, {b}", "{b}, pero antes {a}", "{a} y, una vez hecho, {b}",
          "{a}, y solo entonces {b}", "{b}, pero primero {a}"]
  # As in the English file: an arm is asked for much it cannot do, 12 % of samples are outside parts only.
  outside_share: 0.12
  outside:
    - saluda con la mano
    - pinta el panel
    - suelda la junta
    - vierte el agua
    - clasifica las piezas por color
    - baila
    - escanea el código de barras
    - limpia la mesa
    - apila las cajas
    - atornilla el perno
    - vuelve a la posición inicial
    - mide la temperatura
    - muévete a X {n}, Y {n}, Z {n}
    - "ve al punto X:{n}, Y:{n}, Z:{n}"
    - dirígete a x={n} y={n} z={n}
    - "coloca el efector final en X:{n}, Y:{n}, Z:{n}"
    - mueve la pinza a ({n}, {n}, {n})
    - sitúa la herramienta en X {n} Y {n} Z {n} moviéndote a {speed}
    - pon la punta en {n}, {n}, {n}
    - manda la pinza a x {n} y {n} z {n} en {time}
    - alcanza el punto ({n}, {n}, {n}) a {speed}
    - desplázate a la coordenada X={n}, Y={n}, Z={n}
    - sube la pieza hasta que esté a {length} de altura
    - levanta la pieza {length} por encima de la mesa
    - sube la pieza hasta {length} sobre el banco
    - súbela hasta {length}
    - iza la pieza hasta {length}
    - eleva la pieza a {length}
    - sube el objeto {length}
    - lleva el objeto hasta {length} por encima del suelo
    - mantén la pieza a {length} por encima del banco
    - retrae el brazo {length}
    - recoge el brazo {length}
    - haz el brazo {length} más corto
    - recoge el brazo del todo
    - échalo hacia atrás {length}
    - reduce tu alcance {length}
    - recoge el brazo {length} a {speed}
    - desplázate de lado {length}
    - muévete en línea recta a {speed}
    - barre la mesa de trabajo a {speed}
    - agita la pieza durante {time}
    - vuelve a la posición de inicio
    - ponte a nadar
    - toca el piano
    - lija la superficie
    - sírveme un café
    - escribe tu nombre
    - pega la etiqueta
    - corta el cable
  ending:
    - déjalo ahí diez segundos
    - quédate así 5 segundos
    - no te muevas durante 3 segundos
    - quédate así unos segundos
    - espera ahí veinte segundos
    - aguanta
    - mantenlo ahí
    - mantén esa posición
    - mantenlo quieto
    - quédate en esa postura
    - mantente firme
    - sostenlo así
    - quédate así
  nothing:
    - ¿qué tienes en la pinza?
    - ¿cuánta fuerza tiene tu agarre?
    - buenos días
    - ¿estás listo?
    - buen trabajo
    - ¿cuántas articulaciones tienes?
    - gracias, ha quedado genial
    - hola, brazo
    - ¿qué estás sujetando?
  repeat: ["{n} veces", "{n} veces seguidas", "{n} veces en total", "y hazlo {n} veces", "{n} veces, por favor",
           "{n} veces de seguido", "hazlo {n} veces"]
  again: [", y hazlo otra vez", ". Hazlo otra vez", ", luego repítelo", ", y una vez más", ". Repítelo",
          ", luego haz lo mismo otra vez", " y después una vez más", " y vuelve a hacerlo"]
  correction: ["no, espera, ", "mejor dicho, ", "quiero decir, ", "perdón, ", "olvida eso, ", "no, mejor ",
               "uy, quería decir ", "espera, no, ", "corrijo, ", "perdona, quería decir ", "digo, ", "rectifico, "]
  fillers: [eh, em, ehm, mmm, este, o sea, pues, bueno, a ver, vale, tipo, sabes]
  misheard: ["a|ha", "ha|a", "hasta|asta", "cuatro|cuarto", "cuarto|cuatro", "cien|sien", "vez|ves", "veces|beses",
             "hecho|echo", "ahí|hay", "gira|jira", "codo|todo", "sí|si", "más|mas", "hacia|hacía", "está|esta",
             "muñeca|muñeco"]
