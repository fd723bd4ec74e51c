# French phrasing of the ground_robot (ontology/languages.py): how people say its commands in French.
# Tu and vous, imperative and infinitive ("avance", "avancez", "avancer"), curt and polite. Place
# slots are followed by "vers", "dans", "jusque dans" or a direct object ("rejoins {location}"),
# never "à"/"de", which would contract with the article ("au salon", "du bureau").
language: fr
actions:
  move:
    # neutral verbs only: "avancer" says forward and "reculer" backward (value_verbs), so neither
    # is put before a direction word ("avance en arrière")
    verbs: ["déplace-toi", "déplace-toi", "roule", "roule", "va", "bouge", "dirige-toi", "déplacez-vous",
            "roulez", "allez", "bougez", "rouler"]
    words:
      is_forward:
        "true": ["en avant", "en avant", "vers l'avant", "tout droit", "tout droit devant", "droit devant",
                 "devant toi", "devant vous", "en marche avant"]
        "false": ["en arrière", "en arrière", "vers l'arrière", "en marche arrière", "à reculons",
                  "en reculant"]
    value_verbs:
      is_forward:
        "true": ["avance", "avancez", "avancer", "va tout droit", "continue tout droit", "roule tout droit",
                 "va de l'avant", "fonce tout droit", "file tout droit", "progresse"]
        "false": ["recule", "reculez", "reculer", "fais marche arrière", "faites marche arrière",
                  "reviens en arrière", "roule en arrière", "repars en arrière", "fais machine arrière",
                  "bats en retraite"]
    quantity:
      distance:
        say: ["{q}", "{q}", "de {q}", "de {q}", "sur {q}", "sur une distance de {q}", ", en parcourant {q}",
              "sur un total de {q}", ", en faisant {q}", ", soit {q}", "d'une distance de {q}",
              "sur une longueur de {q}", ", sur {q}"]
      duration:
        say: ["pendant {q}", "pendant {q}", "durant {q}", "pendant une durée de {q}", "{q}",
              "pendant une période de {q}", "pour {q}", "durant une période de {q}", "pendant {q} d'affilée"]
        with: {distance: ["en {q}", "en {q}", "en l'espace de {q}", "pendant {q}", "en un temps de {q}"]}
      linear_speed:
        say: ["à {q}", "à {q}", "à une vitesse de {q}", "avec une vitesse de {q}", "à une allure de {q}",
              "à une vitesse constante de {q}", ", en gardant une vitesse de {q}",
              "en maintenant une vitesse de {q}", ", en roulant à {q}", "à un rythme de {q}",
              "à une vitesse régulière de {q}", "à la vitesse de {q}"]
    manner: ["vite", "rapidement", "lentement", "doucement", "prudemment", "à fond", "à toute vitesse",
             "à toute allure", "tranquillement", "avec précaution", "à vitesse maximale", "en douceur"]

  rotate:
    verbs: ["tourne", "tourne", "pivote", "tourne-toi", "fais une rotation", "tournez", "pivotez",
            "tournez-vous", "tourner", "pivoter", "effectue une rotation", "oriente-toi"]
    words:
      is_clockwise:
        "true": ["dans le sens horaire", "à droite", "à droite", "vers la droite", "sur la droite", "sur ta droite",
                 "sur votre droite", "dans le sens des aiguilles d'une montre", "côté droit"]
        "false": ["dans le sens antihoraire", "à gauche", "à gauche", "vers la gauche", "sur la gauche",
                  "sur ta gauche", "sur votre gauche", "dans le sens inverse des aiguilles d'une montre",
                  "dans le sens contraire des aiguilles d'une montre", "dans le sens trigonométrique"]
    quantity:
      angle:
        say: ["{q}", "de {q}", "de {q}", "d'un angle de {q}", "sur {q}", "d'environ {q}"]
      duration:
        say: ["pendant {q}", "pendant {q}", "durant {q}", "{q}", "pendant une durée de {q}"]
        with: {angle: ["en {q}", "en {q}", "en l'espace de {q}", "pendant {q}"]}
      angular_velocity:
        say: ["à {q}", "à {q}", "à une vitesse de {q}", "avec une vitesse angulaire de {q}", "à un rythme de {q}",
              ", en gardant un rythme de {q}", "à une vitesse constante de {q}", "à raison de {q}",
              "à une vitesse de rotation de {q}"]
    value_verbs:
      is_clockwise:
        "true": ["prends à droite", "prenez à droite", "vire à droite", "braque à droite", "fais un virage à droite",
                 "tourne sur la droite", "oblique à droite", "virez à droite"]
        "false": ["prends à gauche", "prenez à gauche", "vire à gauche", "braque à gauche", "fais un virage à gauche",
                  "tourne sur la gauche", "oblique à gauche", "virez à gauche"]
    # the quantity is said as a noun's complement: "une rotation de 90 degrés"
    nouns: ["fais une rotation de {q}", "fais un virage de {q}", "effectue une rotation de {q}",
            "exécute un virage de {q}", "fais un tour de {q}", "fais un pivot de {q}",
            "réalise une rotation de {q}", "effectue une manœuvre de {q}", "accomplis un virage de {q}",
            "fais une manœuvre de {q}", "opère une rotation de {q}", "effectue un virage de {q}",
            "faites une rotation de {q}", "effectuez un virage de {q}", "faire une rotation de {q}"]
    manner: ["lentement", "rapidement", "doucement", "prudemment", "sur place", "sur toi-même", "sur vous-même",
             "sans avancer"]
    idioms:
      - say: ["fais demi-tour", "faites demi-tour", "fais un demi-tour", "demi-tour", "retourne-toi",
              "fais volte-face", "tourne-toi dans l'autre sens", "faire demi-tour", "effectue un demi-tour",
              "fais un 180", "retournez-vous", "fais-moi un demi-tour", "pivote d'un demi-tour"]
        set: {angle: "180 degrees"}
        then:
          move: {is_forward: {"true": ["dans l'autre sens", "dans le sens opposé", "dans la direction opposée",
                                       "par où tu es venu", "en sens inverse", "dans l'autre direction"]}}
      - say: ["fais un tour complet", "fais un tour sur toi-même", "fais un 360", "fais une rotation complète",
              "fais un tour entier", "effectue un tour complet", "tourne sur toi-même", "fais un cercle complet",
              "faites un tour complet", "pivote d'un tour complet", "faire un tour complet"]
        set: {angle: "360 degrees"}
      - say: ["fais {n} tours sur toi-même", "fais {n} tours complets", "tourne {n} fois sur toi-même",
              "effectue {n} rotations complètes", "tourne en rond {n} fois", "fais un tour complet {n} fois",
              "pivote {n} fois sur toi-même", "fais {n} cercles complets", "faites {n} tours complets",
              "fais {n} fois le tour complet", "fais {n} tours entiers"]
        set: {angle: "{n} circles"}

  go_to_goal:
    say: ["va vers {location}", "va dans {location}", "dirige-toi vers {location}", "rends-toi dans {location}",
          "rejoins {location}", "regagne {location}", "gagne {location}", "navigue vers {location}",
          "roule vers {location}", "déplace-toi vers {location}", "passe dans {location}",
          "retourne dans {location}", "reviens dans {location}", "file dans {location}", "file vers {location}",
          "direction {location}", "cap sur {location}", "mets le cap sur {location}",
          "j'ai besoin de toi dans {location}", "je te veux dans {location}", "emmène-moi dans {location}",
          "trouve ton chemin jusque dans {location}", "va jusque dans {location}", "atteins {location}",
          "dirigez-vous vers {location}", "rendez-vous dans {location}", "rejoignez {location}",
          "allez dans {location}", "aller vers {location}", "rejoindre {location}", "gagner {location}",
          "retourne vers {location}", "reviens vers {location}", "sois dans {location}",
          "j'aimerais que tu ailles dans {location}", "je voudrais que tu sois dans {location}",
          "avance jusque dans {location}", "fonce vers {location}", "en route vers {location}",
          "rentre dans {location}", "retournez dans {location}", "j'aimerais te voir dans {location}"]
    place: ["{name}"]
    idioms:
      - say: ["rentre à la maison", "rentre à la base", "retourne à ta base", "retourne à ta station de charge",
              "va te recharger", "rentre", "retour à la base", "retourne te brancher", "va te mettre en charge",
              "regagne ta base", "rentre chez toi", "retourne sur ton chargeur", "rentrez à la base",
              "va te garer sur ta base"]
        set: {location: docking station}

phrasing:
  # A prefix comes before any form of the verb, an imperative ("roule") as often as an infinitive
  # ("rouler"): none that calls for the infinitive ("peux-tu", "veuillez": "veuillez repars")
  prefix: ["s'il te plaît, ", "s'il vous plaît, ", "robot, ", "hé robot, ", "eh robot, ", "salut robot, ",
           "bon, ", "alors, ", "allez, ", "maintenant, ", "ok robot, ", "d'accord, ", "écoute, ", "écoutez, ",
           "robot, s'il te plaît, ", "vas-y, ", "bon alors, ", "robot, écoute, ", "bonjour robot, "]
  suffix: [" s'il te plaît", " s'il vous plaît", " maintenant", ", merci", " pour moi", ", merci beaucoup",
           " tout de suite", " quand tu peux", " stp", " svp", ", merci bien", " immédiatement"]
  joiners: [", puis ", " puis ", " et ensuite ", " et ", ", ", ". Ensuite, ", ". Après ça, ", ", après ça ",
            "; ", ", ensuite ", ". Puis ", " et après ", ", et puis ", ". ", " et puis ", ", et ensuite, ",
            ". Après, "]
  first: ["d'abord ", "d'abord, ", "pour commencer, ", "tout d'abord, ", "en premier, ", "premièrement, ",
          "avant tout, "]
  last: [", enfin ", ". Enfin, ", " et enfin ", ", et pour finir ", ". Pour finir, ", ", et finalement ",
         ". Finalement, "]
  arrived: [". Une fois là-bas, ", ", et une fois là-bas ", ". Quand tu y es, ", ", puis quand tu arrives ",
            ". Quand tu atteins {place}, ", ". Une fois sur place, ", ". Quand vous y êtes, ",
            ". Dès que tu as rejoint {place}, ", ", et une fois arrivé "]
  ending: ["arrête-toi", "arrête-toi là", "stop", "stoppe", "immobilise-toi", "reste là", "ne bouge plus",
           "attends là", "arrête-toi complètement", "reste immobile", "reste sur place", "fige-toi",
           "ne bouge pas", "repose-toi", "mets-toi à l'arrêt", "arrête de bouger", "halte", "arrêtez-vous",
           "restez là", "marque l'arrêt", "arrête-toi net", "arrête-toi immédiatement", "stoppe net",
           "reste où tu es", "cesse de bouger", "reste tranquille", "immobilisez-vous", "arrêt complet"]
  # {a} and {b} are whole steps; French has no gerund for "after {a_ing}" ("après avoir" needs a participle)
  after: ["{a}, et une fois que c'est fait, {b}", "{b}, mais d'abord {a}", "{b}, mais avant ça, {a}",
          "{a} d'abord, et {b} ensuite", "{a}, et quand tu as fini, {b}", "{a} ; une fois terminé, {b}",
          "{a}, et seulement après, {b}", "{b}, mais commence par ceci : {a}", "avant toute chose, {a}, puis {b}",
          "{a}, et dès que c'est fait, {b}"]
  outside:
    - prends une photo
    - fais une pizza
    - arrose les plantes
    - passe l'aspirateur
    - ramène-moi mes clés
    - appelle ma mère
    - fais un gâteau
    - fais la vaisselle
    - nourris le chat
    - allume la radio
    - baisse le volume
    - lève le bras
    - vole jusqu'au toit
    - monte l'escalier
    - fais clignoter tes lumières
    - dis bonjour à tout le monde
    - compte jusqu'à dix
    - cherche mon téléphone
    - vérifie la température
    - scanne la pièce
    - prends-moi un soda dans le frigo
    - attends-moi
    - filme le salon
    - dis-moi ce que tu vois
    - ferme la fenêtre
    - recharge mon téléphone
    - danse un peu
    - dessine un carré par terre
    - soulève la boîte
    - fais du surplace pendant 5 secondes
    - saute par-dessus le câble
    - regarde derrière toi
    - agite ton bras droit
    - montre la gauche du doigt
    - lâche le ballon derrière toi
    - fais signe vers la droite
    - monte de 2 mètres en volant
    - élève-toi de 50 centimètres
    - déplace-toi en diagonale
    - roule en cercle pendant 10 secondes
    - suis une trajectoire courbe
    - avance en zigzag pendant 4 secondes
    - flotte vers le haut sur 3 pieds
    - lance un petit drone
    - libère le drone que tu as sur le dos
    - déploie un drone derrière toi
    - laisse un drone s'envoler de ton dos
    - ouvre la trappe de largage
    - dépose le colis derrière toi
    - bipe deux fois
    - klaxonne
    - fais clignoter tes phares trois fois
    - déclenche l'alarme
    - émets trois bips
    - siffle deux fois
    - sors la poubelle
    - plie le linge
    - ouvre la porte d'entrée
    - va au {absent}
    - visite le {absent}
    - va dans le {absent}
    - rends-toi au {absent}
  # all masculine and starting with a consonant, so that "le {absent}" and "au {absent}" agree
  absent_places: [garage, jardin, grenier, sous-sol, balcon, couloir, patio, cellier, débarras, vestibule,
                  garde-manger, cagibi]
  # "{place}": any place of the world with its article ("la cuisine", "le bureau"), so that no one place
  # is learnt as a reason to do nothing
  nothing:
    - bonjour
    - comment tu t'appelles ?
    - quel temps fait-il dehors ?
    - je suis crevé aujourd'hui
    - tu m'écoutes ?
    - bien joué, robot
    - qui t'a construit ?
    - qu'est-ce que tu sais faire ?
    - tu m'entends ?
    - où sont les toilettes ?
    - est-ce que {place} est propre ?
    - quelle est la taille du bureau ?
    - "{place} est à l'étage"
    - c'était super, merci
    - laisse tomber
    - attends
    - halte
    - stop
    - reste tranquille
    - ne bouge pas
    - ne fais rien
    - annule ça
    - reste où tu es
    - garde ta position
    - qu'est-ce que tu as dit ?
    - je vais dans {place}
    - mon ami est dans {place}
    - tu aimes la musique ?
    - joue une chanson
    - chante joyeux anniversaire
    - prends-moi en photo
    - fais-moi un sandwich
    - explique-moi comment tu fonctionnes
    - ne va nulle part
    - ne tourne pas encore
    - s'il te plaît, ne va pas dans {place}
    - n'entre pas dans {place}
    - bonsoir
    - coucou robot
    - t'es là ?
    - oublie ça
    - ne recule pas
    - vous êtes là ?
  repeat: ["{n} fois", "{n} fois de suite", "{n} fois d'affilée", "et fais-le {n} fois", "{n} fois s'il te plaît",
           "{n} fois, s'il vous plaît", "à {n} reprises", "{n} fois en tout", "et faites-le {n} fois"]
  again: [", et refais-le", ". Refais-le", ", puis répète ça", ", et encore une fois", ". Recommence",
          ", puis refais la même chose", " et puis une fois de plus", ", et rebelote", ". Encore une fois",
          ". Refaites-le", ", et recommence"]
  correction: ["non attends, ", "en fait, ", "je veux dire ", "pardon, ", "oublie ça, ", "non, plutôt ",
               "oups, je voulais dire ", "attends, non, ", "correction : ", "désolé, je voulais dire ",
               "euh non, ", "non non, ", "enfin non, ", "au temps pour moi, ", "je rectifie : ",
               "non, en fait, "]
  fillers: [euh, heu, bah, ben, bon, alors, genre, en fait, du coup, hum, enfin, voilà, bref, disons]
  misheard: ["vers|vert", "vert|vers", "cent|sans", "sans|cent", "deux|de", "de|deux", "mètres|mettre",
             "mettre|mètres", "mètre|maître", "et|est", "est|et", "à|a", "a|à", "sept|cette", "cette|sept",
             "vingt|vin", "dix|dis", "là|la", "la|là", "ou|où", "où|ou", "droite|droit", "tours|tour",
             "cinq|saint", "salle|sale", "recule|recul"]
  return_home: ["retourne à ton point de départ", "reviens là où tu as commencé", "retourne d'où tu es parti",
                "reviens au point de départ", "retourne à ta position de départ", "rentre à ton point de départ",
                "reviens à l'endroit d'où tu es parti", "retourne là où tu étais au début",
                "retourne à la case départ", "revenez à votre point de départ", "reviens à ta place de départ"]
  leave: ["quitte {place} et ", "quittez {place} et ", "une fois que tu as quitté {place}, ", "quitte {place}, puis ",
          "laisse {place} derrière toi et ", "après avoir quitté {place}, ", "quitter {place}, puis "]
