# Spanish phrasing of the ground robot (ontology/languages.py): how people say its commands in Spanish.
# Templates only: the generator fills in places (with their article, from the world's "es" names),
# Spanish number words and units (rosgpt_local/languages/es.yaml). Canonical values (idioms' `set`,
# the keys of `words`) stay the ontology's English ones; only the words are Spanish. Informal (tú),
# formal (usted), voseo and infinitive forms are mixed, and regional variants (Spain, Latin America).
language: es
actions:
  move:
    verbs: [muévete, muévete, ve, conduce, desplázate, rueda, circula, anda, camina, dirígete, maneja,
            muévase, desplácese, vaya, moverse, desplazarse, ir]
    words:
      is_forward:
        "true": [hacia delante, hacia adelante, adelante, recto, todo recto, de frente, al frente,
                 para adelante, p'alante]
        "false": [hacia atrás, hacia atrás, atrás, para atrás, marcha atrás, en reversa, de reversa,
                  de espaldas]
    value_verbs:
      is_forward:
        "true": [avanza, avanza, sigue recto, sigue adelante, ve recto, ve todo recto, continúa hacia delante,
                 tira para adelante, echa para adelante, avance, avanzar, siga recto]
        "false": [retrocede, retrocede, da marcha atrás, recula, échate para atrás, ve marcha atrás,
                  vuelve hacia atrás, dale reversa, ve en reversa, retroceda, retroceder, dé marcha atrás]
    quantity:
      distance:
        say: ["{q}", "{q}", "{q}", "durante {q}", "una distancia de {q}", ", recorriendo {q}",
              "un total de {q}", ", cubriendo {q}", ", desplazándote {q}", "a lo largo de {q}",
              "hasta completar {q}", "una distancia total de {q}"]
      duration:
        say: ["durante {q}", "durante {q}", "por {q}", "durante un periodo de {q}", "{q}",
              "durante un tiempo de {q}", "por espacio de {q}", "a lo largo de {q}", "durante un lapso de {q}"]
        with: {distance: ["en {q}", "en {q}", "durante {q}", "en un plazo de {q}", "a lo largo de {q}",
                          "en un tiempo de {q}"]}
      linear_speed:
        say: ["a {q}", "a {q}", "a una velocidad de {q}", "con una velocidad de {q}", "a una velocidad constante de {q}",
              ", manteniendo una velocidad de {q}", "mientras mantienes una velocidad de {q}", ", yendo a {q}",
              "a razón de {q}", "con una velocidad constante de {q}", "a un ritmo de {q}",
              "a una velocidad fija de {q}"]
    manner: [rápido, rápidamente, despacio, lentamente, con cuidado, a toda velocidad, a máxima velocidad,
             suavemente, deprisa, despacito, con calma, a toda pastilla]

  rotate:
    verbs: [gira, gira, rota, gírate, pivota, voltea, da un giro, gire, rote, girar, rotar]
    words:
      is_clockwise:
        "true": [en sentido horario, a la derecha, hacia la derecha, a tu derecha, en el sentido de las agujas del reloj,
                 en el sentido de las manecillas del reloj, a mano derecha, por la derecha]
        "false": [en sentido antihorario, a la izquierda, hacia la izquierda, a tu izquierda,
                  en sentido contrario a las agujas del reloj, en sentido contrario a las manecillas del reloj,
                  a mano izquierda, por la izquierda, en sentido contrahorario]
    quantity:
      angle:
        say: ["{q}", "{q}", "un ángulo de {q}", "un total de {q}", "hasta completar {q}"]
      duration:
        say: ["durante {q}", "durante {q}", "por {q}", "{q}", "a lo largo de {q}"]
        with: {angle: ["en {q}", "durante {q}", "a lo largo de {q}", "en un lapso de {q}"]}
      angular_velocity:
        say: ["a {q}", "a {q}", "a una velocidad de {q}", "con una velocidad angular de {q}", "a razón de {q}",
              ", manteniendo un ritmo de {q}", "a una velocidad constante de {q}", "a una velocidad angular de {q}",
              "con un ritmo de giro de {q}"]
    value_verbs:
      is_clockwise:
        "true": [gira a la derecha, tuerce a la derecha, dobla a la derecha, toma la derecha, coge la derecha,
                 vira a la derecha, da un giro a la derecha, voltea a la derecha, gire a la derecha]
        "false": [gira a la izquierda, tuerce a la izquierda, dobla a la izquierda, toma la izquierda,
                  coge la izquierda, vira a la izquierda, da un giro a la izquierda, voltea a la izquierda,
                  gire a la izquierda]
    nouns: ["haz un giro de {q}", "da un giro de {q}", "realiza una rotación de {q}", "ejecuta un giro de {q}",
            "haz una rotación de {q}", "da una vuelta de {q}", "efectúa un giro de {q}",
            "lleva a cabo una rotación de {q}", "completa un giro de {q}", "haz una maniobra de giro de {q}",
            "realiza un giro de {q}", "ejecuta una rotación de {q}", "pega un giro de {q}",
            "hazme un giro de {q}"]
    manner: [despacio, lentamente, rápido, rápidamente, con cuidado, en el sitio, sin moverte del sitio,
             en el lugar, sobre ti mismo, sobre tu propio eje]
    idioms:
      - say: [da media vuelta, date la vuelta, da la vuelta, date media vuelta, haz un giro en U, gira en U,
              haz un cambio de sentido, vuélvete, ponte mirando hacia el otro lado, voltéate, date vuelta,
              da la vuelta en redondo, haz un giro de ciento ochenta grados]
        set: {angle: "180 degrees"}
        then:
          move: {is_forward: {"true": [en sentido contrario, en dirección contraria, por donde has venido,
                                       por donde viniste, en la otra dirección, hacia el otro lado,
                                       en sentido opuesto]}}
      - say: [da una vuelta completa, haz un círculo completo, da una vuelta entera, da un giro completo,
              haz una rotación completa, gira una vuelta entera, completa una vuelta entera,
              da una revolución completa, gira sobre ti mismo una vuelta completa]
        set: {angle: "360 degrees"}
      - say: ["gira en círculo {n} veces", "da {n} vueltas completas", "haz {n} giros completos",
              "da {n} vueltas enteras", "gira sobre ti mismo {n} veces", "haz {n} círculos completos",
              "completa {n} vueltas", "da {n} vueltas sobre ti mismo", "gira {n} vueltas completas",
              "da vueltas en círculo {n} veces", "completa {n} revoluciones"]
        set: {angle: "{n} circles"}

  go_to_goal:
    say: ["ve a {location}", "ve a {location}", "vete a {location}", "dirígete a {location}",
          "navega hasta {location}", "ve hasta {location}", "llega hasta {location}", "conduce hasta {location}",
          "muévete a {location}", "acércate a {location}", "pasa a {location}", "desplázate hasta {location}",
          "regresa a {location}", "vuelve a {location}", "ven a {location}", "te necesito en {location}",
          "llévame a {location}", "busca el camino hasta {location}", "rueda hasta {location}",
          "acércate hasta {location}", "ponte en {location}", "métete en {location}", "entra en {location}",
          "quiero que vayas a {location}", "me gustaría que fueras a {location}", "necesito que estés en {location}",
          "quiero que estés en {location}", "vaya a {location}", "diríjase a {location}", "ir a {location}",
          "dirigirse a {location}", "andá a {location}", "vení a {location}", "vete para {location}",
          "ve para {location}", "llégate a {location}", "colócate en {location}", "sitúate en {location}",
          "haz el favor de ir a {location}", "pásate por {location}", "tira para {location}",
          "encamínate a {location}", "anda a {location}"]
    place: ["{name}"]
    no_article: [casa, base]
    idioms:
      - say: [ve a casa, vete a casa, vuelve a casa, regresa a casa, vuelve a la base, regresa a la base,
              vuelve a tu base, vuelve al cargador, ve a cargarte, vete a cargar la batería,
              vuelve a tu estación de carga, acóplate a la base, vuelve a tu sitio de carga, regresa a base]
        set: {location: docking station}

phrasing:
  # Prefixes stand before an imperative or an infinitive clause, so they are interjections and
  # vocatives: "puedes ..." / "quiero que ..." would need the infinitive or the subjunctive of the
  # clause's own verb, which a prefix cannot change.
  prefix: ["por favor, ", "por favor ", "robot, ", "oye robot, ", "oye, robot, ", "hola robot, ", "robot, por favor, ",
           "venga, ", "vamos, ", "bueno, ", "a ver, ", "ahora ", "vale, ", "ok robot, ", "escucha, ", "oiga, ",
           "mira, ", "dale, ", "órale, ", "bien, ", "ahora, por favor, ", "oye, por favor, "]
  suffix: [" por favor", ", por favor", " ya", ", gracias", " ahora", " ahora mismo", ", muchas gracias",
           " enseguida", " cuando puedas", " si puedes", ", porfa", " de inmediato"]
  joiners: [", luego ", " luego ", " y luego ", " y ", ", ", ". Luego ", ". Después, ", ", después ", "; ",
            ", a continuación ", ". A continuación, ", " y después ", ", y luego ", ". ", " y entonces ",
            ", y después de eso ", ". Acto seguido, ", " y a continuación ", ", seguidamente ", ". Y luego "]
  first: ["primero ", "primero, ", "para empezar, ", "lo primero, ", "antes que nada, ", "en primer lugar, "]
  last: [", finalmente ", ". Finalmente, ", " y finalmente ", ", por último ", ". Por último, ", " y por último ",
         " y para terminar ", ". Para acabar, "]
  arrived: [". Una vez allí, ", ", y una vez allí ", ". Cuando llegues, ", ", y cuando llegues ",
            ". Cuando llegues a {place}, ", ". Al llegar, ", ", y al llegar ", ". En cuanto llegues a {place}, ",
            ". Una vez que estés allí, "]
  ending: [para, detente, quédate ahí, párate, quédate quieto, no te muevas, espera ahí, detente por completo,
           frena, quédate parado, alto, para en seco, frena del todo, quédate donde estás, permanece ahí,
           detente ahí mismo, para de inmediato, quédate allí, para ya, deténgase, quédese ahí, descansa,
           para ahí, frena por completo, detente en seco, haz un alto, quédate quietecito]
  # The clauses are imperatives (or infinitives), so the order words are said around them; the
  # English "after {a_ing}" needs a Spanish gerund/infinitive form of the clause, which no template
  # can make (training/data.py's _gerund is English), so no entry uses {a_ing}.
  after: ["{a} y, cuando termines, {b}", "{b}, pero antes {a}", "{b}, pero primero {a}",
          "{a} y, una vez hecho, {b}", "{a}, y solo entonces {b}", "{b}; eso sí, antes {a}",
          "{a} y, en cuanto acabes, {b}", "antes de nada, {a}, y después {b}"]
  outside:
    - haz una foto
    - prepara una pizza
    - riega las plantas
    - pasa la aspiradora
    - tráeme las llaves
    - pon algo de música
    - llama a mi madre
    - hornea un pastel
    - friega los platos
    - dale de comer al gato
    - enciende la radio
    - baja el volumen
    - levanta el brazo
    - vuela hasta el tejado
    - sube las escaleras
    - haz parpadear las luces
    - saluda a todo el mundo
    - cuenta hasta diez
    - busca mi móvil
    - mira la temperatura
    - escanea la habitación
    - tráeme un refresco de la nevera
    - espérame
    - graba el salón
    - dime qué ves
    - cierra la ventana
    - carga mi teléfono
    - baila un poco
    - dibuja un cuadrado en el suelo
    - levanta la caja
    - quédate flotando 5 segundos
    - salta por encima del cable
    - mira qué hay detrás de ti
    - agita el brazo derecho
    - señala a la izquierda
    - suelta el globo que tienes detrás
    - haz una señal hacia la derecha
    - sube volando 2 metros
    - elévate 50 centímetros
    - muévete en diagonal
    - conduce en círculo durante 10 segundos
    - sigue una trayectoria curva
    - muévete haciendo eses durante 4 segundos
    - flota hacia arriba 3 pies
    - lanza un dron pequeño
    - suelta el dron que llevas encima
    - despliega un dron detrás de ti
    - deja que un dron despegue de tu espalda
    - abre la compuerta de liberación
    - deja el paquete detrás de ti
    - pita dos veces
    - toca el claxon
    - toca la bocina
    - haz parpadear las luces tres veces
    - activa la alarma
    - pita tres veces
    - silba dos veces
    - limpia los cristales
    - pon la lavadora
    - ordena la habitación
    - ve al {absent}
    - visita el {absent}
    - entra en el {absent}
  # All masculine, so that "al {absent}" / "el {absent}" above agree with every one of them.
  absent_places: [garaje, jardín, desván, sótano, balcón, patio trasero, lavadero, pasillo, trastero, patio,
                  ático, recibidor, porche, vestidor]
  # "{place}": any place of the world with its article ("la cocina", "el salón"; never after "a", which
  # would need "al"), so that no one place is learnt as a reason to do nothing
  nothing:
    - buenos días
    - ¿qué tal estás hoy?
    - ¿cómo te llamas?
    - ¿qué tiempo hace fuera?
    - hoy estoy muy cansado
    - ¿me estás escuchando?
    - buen trabajo, robot
    - ¿quién te ha construido?
    - ¿qué sabes hacer?
    - ¿me oyes?
    - ¿dónde está el baño?
    - ¿hay alguien en {place}?
    - ¿cómo de grande es la oficina?
    - "{place} está arriba"
    - ha estado genial, gracias
    - olvídalo
    - espera
    - alto
    - para
    - quédate quieto
    - quieto
    - no hagas nada
    - cancela eso
    - quédate donde estás
    - mantén tu posición
    - ¿qué has dicho?
    - mi amigo está en {place}
    - ¿te gusta la música?
    - pon una canción
    - canta cumpleaños feliz
    - hazme una foto
    - prepárame un bocadillo
    - explícame cómo funcionas
    - no te vayas a ninguna parte
    - no gires todavía
    - por favor, no entres en {place}
    - no vayas hacia {place}
    - hola
    - buenas tardes
    - ¿qué hora es?
    - muchas gracias
    - déjalo
    - ¿estás ahí?
    - ¿qué onda, robot?
    - no te muevas de ahí
    - espera un momento
    - ¿cómo andas?
    - no avances todavía
  repeat: ["{n} veces", "{n} veces seguidas", "{n} veces en total", "y hazlo {n} veces", "{n} veces, por favor",
           "{n} veces de seguido", "{n} veces consecutivas", "hazlo {n} veces"]
  again: [", y hazlo otra vez", ". Hazlo otra vez", ", luego repítelo", ", y una vez más", ". Repítelo",
          ", luego haz lo mismo otra vez", " y después una vez más", ". Otra vez", " y vuelve a hacerlo",
          ". Vuelve a hacerlo", ", y repítelo"]
  correction: ["no, espera, ", "mejor dicho, ", "quiero decir, ", "perdón, ", "olvida eso, ", "no, mejor ",
               "uy, quería decir ", "espera, no, ", "corrijo, ", "perdona, quería decir ", "digo, ",
               "no, no, ", "me equivoqué, ", "rectifico, ", "en realidad, ", "perdón, me confundí, "]
  fillers: [eh, em, ehm, mmm, este, o sea, pues, bueno, a ver, vale, tipo, sabes, mira, pues nada]
  # "word|as written": homophones (h is silent; b/v; s/c/z with seseo) and what recognisers and
  # hurried typists write (a dropped accent).
  misheard: ["a|ha", "ha|a", "hasta|asta", "cuatro|cuarto", "cuarto|cuatro", "cien|sien", "vez|ves", "veces|beses",
             "hecho|echo", "ahí|hay", "hay|ahí", "gira|jira", "casa|caza", "vaya|valla", "está|esta", "más|mas",
             "sí|si", "hacia|hacía", "atrás|atras", "salón|salon"]
  return_home: ["vuelve a donde empezaste", "regresa a tu punto de partida", "vuelve al punto de partida",
                "vuelve al sitio de donde saliste", "regresa al lugar de donde saliste", "vuelve adonde estabas al principio",
                "regresa a tu posición inicial", "vuelve al punto de salida", "de vuelta a tu punto de partida",
                "vuelve a donde estabas al empezar"]
  leave: ["sal de {place} y ", "sal de {place} y luego ", "abandona {place} y ", "en cuanto salgas de {place}, ",
          "sal de {place}, luego ", "vete de {place} y ", "cuando hayas salido de {place}, ", "márchate de {place} y "]
