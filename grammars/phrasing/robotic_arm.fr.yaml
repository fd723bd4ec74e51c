# French phrasing of the robotic_arm (ontology/languages.py): how people say its commands in French.
# Tu and vous, imperative and infinitive ("tourne", "tournez", "faire tourner"), curt and polite.
# A joint's words carry their own article ("le coude", "l'épaule", "la pince"): the joints' genders
# differ, so a template says "{joint_name}" alone, as a direct object, never "le {joint_name}".
language: fr
actions:
  move_joint:
    say:
      - "tourne {joint_name} {direction:clockwise|counterclockwise} de {angle}[ à {speed}]"
      - "fais tourner {joint_name} de {angle} {direction:clockwise|counterclockwise}[ à {speed}]"
      - "tourne {joint_name} de {angle} {direction:clockwise|counterclockwise}"
      - "fais pivoter {joint_name} de {angle} {direction:clockwise|counterclockwise}[ à une vitesse de {speed}]"
      - "fais pivoter {joint_name:wrist|base} {direction:clockwise|counterclockwise} de {angle}"
      - "fais tourner {joint_name:base|wrist|gripper} de {angle} {direction:clockwise|counterclockwise}"
      - "tourne {joint_name} {direction:clockwise|counterclockwise}[ à {speed}]"
      - "lève {joint_name:shoulder|elbow|wrist} de {angle}{direction=up}[ à {speed}]"
      - "relève {joint_name:shoulder|elbow|wrist} de {angle}{direction=up}"
      - "abaisse {joint_name:shoulder|elbow|wrist} de {angle}{direction=down}[ à {speed}]"
      - "baisse {joint_name:shoulder|elbow|wrist} de {angle}{direction=down}"
      - "bouge {joint_name} {direction:up|down} de {angle}[ à {speed}]"
      - "déplace {joint_name} {direction} de {angle}[ à {speed}]"
      - "plie {joint_name:elbow|wrist} {direction:up|down} de {angle}"
      - "incline {joint_name:wrist|shoulder} {direction:up|down} de {angle}"
      - "fais pivoter {joint_name:shoulder|base} {direction:clockwise|counterclockwise} de {angle}[ à {speed}]"
      - "bouge {joint_name} de {angle} à {speed} {direction}"
      - "fais tourner {joint_name} de {angle}[ à {speed}]"
      - "bouge {joint_name} de {angle}"
      - "tourne {joint_name} {direction:clockwise|counterclockwise} de {angle} en {duration}"
      - "prends {duration} pour faire pivoter {joint_name:shoulder|base} de {angle} {direction:clockwise|counterclockwise}"
      - "amène {joint_name:shoulder|elbow|wrist} {direction:up|down} de {angle} en {duration}"
      - "monte {joint_name:shoulder|elbow|wrist} de {angle}{direction=up}"
      - "descends {joint_name:shoulder|elbow|wrist} de {angle}{direction=down}[ à {speed}]"
      - "tournez {joint_name} {direction:clockwise|counterclockwise} de {angle}[ à {speed}]"
      - "levez {joint_name:shoulder|elbow|wrist} de {angle}{direction=up}"
      - "faire tourner {joint_name} {direction:clockwise|counterclockwise} de {angle}"
      - "lever {joint_name:shoulder|elbow|wrist} de {angle}{direction=up}[ à {speed}]"
      - "rotation de {angle} {direction:clockwise|counterclockwise} pour {joint_name}"
      - "oriente {joint_name} {direction} de {angle}"
    say_own:
      - "tourne {joint_name} {direction:clockwise|counterclockwise} de {angle} en l'espace de {duration}"
      - "fais tourner {joint_name} de {angle} {direction:clockwise|counterclockwise} en {duration}"
      - "effectue avec {joint_name} une rotation de {angle} {direction:clockwise|counterclockwise} qui dure {duration}"
      - "fais pivoter {joint_name} de {angle} {direction:clockwise|counterclockwise} sur une durée de {duration}"
    words:
      joint_name:
        base: ["la base", "le socle", "la base du bras"]
        shoulder: ["l'épaule", "l'articulation de l'épaule"]
        elbow: ["le coude", "l'articulation du coude"]
        wrist: ["le poignet", "l'articulation du poignet", "la main"]
        gripper: ["la pince", "le préhenseur"]
      direction:
        clockwise: ["dans le sens horaire", "dans le sens des aiguilles d'une montre", "vers la droite", "à droite"]
        counterclockwise: ["dans le sens antihoraire", "dans le sens inverse des aiguilles d'une montre",
                           "vers la gauche", "à gauche", "dans le sens trigonométrique"]
        up: ["vers le haut", "en haut"]
        down: ["vers le bas", "en bas"]
    quantity:
      angle: {}
      speed: {}
      duration: {}

  extend_arm:
    say:
      - "déploie le bras de {extension_length}[ à {speed}]"
      - "étends le bras de {extension_length}"
      - "tends le bras de {extension_length}"
      - "étire le bras de {extension_length}[ à une vitesse de {speed}]"
      - "déploie-toi de {extension_length}[ à {speed}]"
      - "pousse le bras de {extension_length}"
      - "allonge le bras de {extension_length}"
      - "étends le bras"
      - "déploie le bras à {speed}"
      - "avance le bras de {extension_length}[ à {speed}]"
      - "fais sortir l'avant-bras de {extension_length}"
      - "pousse le bras de {extension_length} en {duration}"
      - "prends {duration} pour tendre le bras de {extension_length}"
      - "sors le bras de {extension_length}"
      - "étendez le bras de {extension_length}[ à {speed}]"
      - "déployer le bras de {extension_length}"
      - "tends-toi de {extension_length}"
      - "déploie le bras"
    say_own:
      - "rallonge le bras de {extension_length}[ à {speed}]"
      - "prolonge le bras de {extension_length}"
      - "allonge-toi de {extension_length}"
      - "rends le bras plus long de {extension_length}"
      - "augmente ta portée de {extension_length}"
      - "étire-toi de {extension_length} en {duration}"
      - "déploie le bras de {extension_length} en l'espace de {duration}"
    quantity:
      extension_length: {}
      speed: {}
      duration: {}

  grip_object:
    say:
      - "saisis l'objet avec une force de {force}[ pendant {duration}]"
      - "attrape l'objet avec {force}"
      - "ferme la pince avec {force}[ pendant {duration}]"
      - "saisis l'objet"
      - "agrippe l'objet avec une force de {force}"
      - "serre l'objet[ pendant {duration}]"
      - "applique une force de préhension de {force}"
      - "tiens l'objet avec {force} pendant {duration}"
      - "ramasse l'objet avec une force de {force}"
      - "soulève l'objet avec une force de {force}"
      - "utilise une force de {force} pour tenir l'objet"
      - "pince l'objet avec {force}"
      - "serre-le avec {force}[ pendant {duration}]"
      - "ferme la pince"
      - "serre l'objet avec {force}"
      - "prends la pièce avec une force de {force}"
      - "attrape-le"
      - "prends-le en utilisant {force}"
      - "applique {force} pour prendre l'objet"
      - "ferme la pince à fond"
      - "referme complètement la pince"
      - "saisissez l'objet avec {force}[ pendant {duration}]"
      - "saisir l'objet avec une force de {force}"
      - "empoigne l'objet"
      - "chope l'objet"
    say_own:
      - "utilise {force} pour soulever la pièce"
      - "soulève-la avec {force}"
      - "lève la pièce en appliquant {force}"
    quantity:
      force: {}
      # after the template's own "pendant": "pendant une durée de 10 secondes", "pendant bien 10 secondes"
      duration: {slot: ["{q}", "{q}", "{q}", "une période de {q}", "une durée de {q}", "{q} au total", "bien {q}",
                        "un total de {q}"]}

  release_grip:
    say: ["relâche l'objet", "lâche", "lâche-le", "ouvre la pince", "relâche ta prise", "lâche l'objet",
          "dépose l'objet et lâche-le", "laisse-le aller", "lâche prise", "libère l'objet", "desserre la pince",
          "ouvre la main", "relâchez l'objet", "ouvrez la pince", "ouvrir la pince", "lâche tout",
          "pose l'objet et ouvre la pince"]

  set_orientation:
    # the words are complements that agree with no noun ("à la verticale", "vers le bas")
    say:
      - "oriente la pince {orientation}"
      - "mets la pince {orientation}"
      - "place l'effecteur {orientation}"
      - "tourne la pince {orientation}"
      - "mets l'outil {orientation}"
      - "pointe la pince {orientation:upright|downward}"
      - "positionne l'effecteur terminal {orientation}"
      - "oriente l'outil {orientation:upright|horizontal|inverted}"
      - "tiens l'outil {orientation}"
      - "orientez la pince {orientation}"
      - "passe la pince {orientation}"
      - "orienter l'effecteur {orientation}"
      - "bascule l'outil {orientation:horizontal|inverted}"
    words:
      orientation:
        upright: ["à la verticale", "vers le haut", "en position verticale"]
        horizontal: ["à l'horizontale", "à plat", "en position horizontale", "de niveau"]
        downward: ["vers le bas", "vers le sol", "en direction du sol"]
        inverted: ["à l'envers", "tête en bas", "en position inversée", "sens dessus dessous"]

phrasing:
  # A prefix comes before any form of the verb, an imperative ("roule") as often as an infinitive
  # ("rouler"): none that calls for the infinitive ("peux-tu", "veuillez": "veuillez repars")
  prefix: ["s'il te plaît, ", "s'il vous plaît, ", "bras, ", "robot, ", "hé robot, ", "maintenant, ", "ok, ",
           "d'accord, ", "bon, ", "allez, ", "alors, "]
  suffix: [" s'il te plaît", " s'il vous plaît", " maintenant", ", merci", " doucement", " avec précaution",
           " délicatement"]
  joiners: [", puis ", " et ensuite ", " et ", ", ", ". Ensuite, ", ". Après ça, ", "; ", ", ensuite ",
            " puis ", ", et puis "]
  first: ["d'abord ", "d'abord, ", "tout d'abord, ", "pour commencer, "]
  last: [", enfin ", ". Enfin, ", " et enfin ", ", et pour finir "]
  # {a} and {b} are whole steps; French has no gerund for "after {a_ing}" ("après avoir" needs a participle)
  after: ["{a}, et une fois que c'est fait, {b}", "{b}, mais d'abord {a}", "{a} d'abord, et {b} ensuite",
          "{b}, mais avant ça, {a}", "{a}, et seulement après, {b}", "{a}, et dès que c'est fait, {b}"]
  outside_share: 0.12
  outside:
    - fais coucou
    - peins le panneau
    - soude la jointure
    - verse l'eau
    - trie les pièces par couleur
    - danse
    - scanne le code-barres
    - essuie la table
    - empile les boîtes
    - visse le boulon
    - retourne à la position de départ
    - mesure la température
    - va en X {n}, Y {n}, Z {n}
    - va au point X:{n}, Y:{n}, Z:{n}
    - dirige-toi vers x={n} y={n} z={n}
    - positionne l'effecteur en X:{n}, Y:{n}, Z:{n}
    - déplace la pince en ({n}, {n}, {n})
    - place l'outil en X {n} Y {n} Z {n} à {speed}
    - mets la pointe en {n}, {n}, {n}
    - envoie la pince en x {n} y {n} z {n} en {time}
    - atteins le point ({n}, {n}, {n}) à {speed}
    - décale-toi jusqu'à la coordonnée X={n}, Y={n}, Z={n}
    - monte la pièce jusqu'à ce qu'elle soit à {length} de haut
    - amène la pièce à {length} au-dessus de l'établi
    - lève-la jusqu'à {length}
    - hisse la pièce jusqu'à {length}
    - élève la pièce à {length}
    - monte l'objet de {length}
    - porte l'objet jusqu'à {length} au-dessus du sol
    - garde la pièce à {length} au-dessus de l'établi
    - rétracte-toi de {length}
    - rentre le bras de {length}
    - raccourcis le bras de {length}
    - rentre complètement le bras
    - ramène-le de {length} en arrière
    - réduis ta portée de {length}
    - ramène le bras de {length} à {speed}
    - glisse latéralement de {length}
    - déplace-toi en ligne droite à {speed}
    - balaie l'établi à {speed}
    - secoue la pièce pendant {time}
    - retourne en veille
    - retourne en position initiale
    - nage
    - joue du piano
    - replie le bras de {length}
    - range la pièce dans le bac
  ending:
    - laisse-le là dix secondes
    - reste comme ça 5 secondes
    - ne bouge pas pendant 3 secondes
    - reste comme ça quelques secondes
    - attends là vingt secondes
    - tiens-le
    - maintiens-le là
    - garde cette position
    - garde-le immobile
    - reste dans cette pose
    - reste stable
    - ne bouge plus
    - maintiens la position
    - reste comme ça
  nothing:
    - quelle est la force de ta pince ?
    - bonjour
    - tu es prêt ?
    - beau travail
    - combien d'articulations as-tu ?
    - merci, c'était parfait
    - salut le bras
    - c'est quoi, cet objet ?
    - bien joué
  repeat: ["{n} fois", "{n} fois de suite", "{n} fois d'affilée", "et fais-le {n} fois", "{n} fois s'il te plaît",
           "{n} fois, s'il vous plaît", "à {n} reprises", "{n} fois en tout"]
  again: [", et refais-le", ". Refais-le", ", puis répète ça", ", et encore une fois", ". Recommence",
          ", puis refais la même chose", " et puis une fois de plus", ", et rebelote", ". Encore une fois"]
  correction: ["non attends, ", "en fait, ", "je veux dire ", "pardon, ", "oublie ça, ", "non, plutôt ",
               "oups, je voulais dire ", "attends, non, ", "correction : ", "désolé, je voulais dire ",
               "euh non, ", "non non, ", "au temps pour moi, "]
  fillers: [euh, heu, bah, ben, bon, alors, genre, en fait, du coup, hum, enfin, bref]
  misheard: ["vers|vert", "vert|vers", "cent|sans", "sans|cent", "deux|de", "de|deux", "mètres|mettre",
             "mettre|mètres", "et|est", "est|et", "à|a", "a|à", "sept|cette", "cette|sept", "vingt|vin",
             "dix|dis", "ou|où", "où|ou", "droite|droit", "haut|eau", "coude|coud", "pince|pinces",
             "serre|sert", "cinq|saint"]
