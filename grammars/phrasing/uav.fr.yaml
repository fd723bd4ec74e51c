# French phrasing of the uav (ontology/languages.py): how people say its commands in French.
# Tu and vous, imperative and infinitive ("vole", "volez", "voler"), curt and polite.
language: fr
actions:
  navigate_to_point:
    say: ["vole jusqu'au point {coordinates}", "navigue jusqu'au point {coordinates}", "va au point {coordinates}",
          "dirige-toi vers les coordonnées {coordinates}", "rends-toi au point {coordinates}",
          "vole jusqu'au point de passage {coordinates}", "navigue vers la position {coordinates}",
          "va aux coordonnées {coordinates}", "déplace-toi jusqu'à la position {coordinates}",
          "rejoins le point {coordinates}", "gagne la position {coordinates}", "mets le cap sur {coordinates}",
          "vole vers le point situé en {coordinates}", "rendez-vous aux coordonnées {coordinates}",
          "volez jusqu'au point {coordinates}", "aller au point {coordinates}", "cap sur le point {coordinates}",
          "direction les coordonnées {coordinates}", "atteins le point {coordinates}"]

  fly:
    say:
      - "vole {direction:north|south|east|west|forward|backward|left|right}[ à {speed}] pendant {duration}"
      - "vole {direction:north|south|east|west|forward|backward|left|right} pendant {duration}[ à {speed}]"
      - "dirige-toi {direction:north|south|east|west} pendant {duration}[ à {speed}]"
      - "vole {direction:north|south|east|west|forward|backward|left|right}[ à {speed}]"
      - "déplace-toi {direction:forward|backward|left|right} pendant {duration}"
      - "file {direction:north|south|east|west} à une vitesse de {speed}[ pendant {duration}]"
      - "vole en croisière {direction:north|south|east|west|forward}[ à {speed}] pendant {duration}"
      - "vole {direction:north|south|east|west|forward} à une altitude de {altitude}[ à {speed}][ pendant {duration}]"
      - "vole {direction:north|south|east|west|forward|backward|left|right} à {speed}[ pendant {duration}]"
      - "maintiens une altitude de {altitude} et vole {direction:north|south|east|west|forward} pendant {duration}"
      - "vole à {speed} {direction:north|south|east|west|forward|backward}[ pendant {duration}]"
      - "va {direction:north|south|east|west|forward|backward|left|right} pendant {duration}"
      - "décale-toi {direction:left|right} pendant {duration}"
      - "vole pendant {duration}[ à {speed}]"
      - "vole à {speed} pendant {duration}"
      - "continue de voler pendant {duration}"
      - "volez {direction:north|south|east|west|forward|backward|left|right} pendant {duration}[ à {speed}]"
      - "voler {direction:north|south|east|west|forward} pendant {duration}"
      - "avance {direction:forward}[ à {speed}] pendant {duration}"
      - "recule pendant {duration}{direction=backward}[ à {speed}]"
      - "monte à {altitude}{direction=up}[ à {speed}]"
      - "grimpe jusqu'à {altitude}{direction=up}"
      - "élève-toi à une altitude de {altitude}{direction=up}"
      - "monte jusqu'à {altitude}{direction=up}[ à {speed}]"
      - "monte à une altitude de {altitude}{direction=up}[ à une vitesse de {speed}]"
      - "grimpe à une hauteur de {altitude}{direction=up}"
      - "augmente ton altitude jusqu'à {altitude}{direction=up}"
      - "prends de l'altitude jusqu'à atteindre {altitude}{direction=up}"
      - "décolle et monte à {altitude}{direction=up}"
      - "effectue une montée verticale jusqu'à {altitude}{direction=up}[ à {speed}]"
      - "montez à {altitude}{direction=up}"
      - "prends de la hauteur jusqu'à {altitude}{direction=up}"
      - "descends à {altitude}{direction=down}[ à {speed}]"
      - "descends à une altitude de {altitude}{direction=down}"
      - "baisse ton altitude à {altitude}{direction=down}"
      - "redescends à {altitude}{direction=down}"
      - "redescends jusqu'à {altitude}{direction=down}[ à {speed}]"
      - "réduis ton altitude à {altitude}{direction=down}"
      - "descendez jusqu'à {altitude}{direction=down}"
      - "perds de l'altitude jusqu'à {altitude}{direction=down}"
      - "monte[ à {speed}] pendant {duration}{direction=up}"
      - "grimpe pendant {duration}{direction=up}[ à {speed}]"
      - "prends de la hauteur pendant {duration}{direction=up}"
      - "descends[ à {speed}] pendant {duration}{direction=down}"
      - "perds de l'altitude pendant {duration}{direction=down}"
      - "vole {direction:up|down} pendant {duration}[ à {speed}]"
      - "vole {direction:up|down} jusqu'à {altitude}"
      - "monte à {speed} jusqu'à atteindre {altitude}{direction=up}"
      - "continue de monter à {speed} jusqu'à {altitude}{direction=up}"
      - "vole {direction:north|south|east|west|forward|backward|left|right} sur {distance}[ à {speed}]"
      - "vole {direction:north|south|east|west|forward|backward|left|right} sur une distance de {distance}[ à {speed}]"
      - "vole {direction:north|south|east|west|forward|backward} sur un total de {distance}[ à {speed}]"
      - "vole {distance} {direction:north|south|east|west|forward|backward|left|right}[ à {speed}]"
      - "file {direction:north|south|east|west|forward} sur {distance}[ à une vitesse de {speed}]"
      - "parcours {distance} {direction:north|south|east|west|forward}[ à {speed}]"
      - "couvre {distance} en allant {direction:north|south|east|west|forward}[ à {speed}]"
      - "fais {distance} {direction:north|south|east|west|forward|backward|left|right}"
      - "déplace-toi {direction:forward|backward|left|right} de {distance}[ à {speed}]"
      - "dirige-toi {direction:north|south|east|west} sur {distance}[ à {speed}]"
      - "vole[ à {speed}] sur {distance}"
      - "vole {direction:forward} à {speed} jusqu'à avoir parcouru {distance}"
      - "avance {direction:forward} sur {distance}[, en maintenant {speed}]"
      - "recule de {distance}{direction=backward}[ à {speed}]"
      - "volez {distance} {direction:north|south|east|west}[ à {speed}]"
    words:
      direction:
        forward: ["tout droit", "vers l'avant", "en avant", "droit devant"]
        backward: ["en arrière", "vers l'arrière", "à reculons"]
        left: ["à gauche", "vers la gauche", "sur la gauche", "latéralement vers la gauche"]
        right: ["à droite", "vers la droite", "sur la droite", "latéralement vers la droite"]
        north: ["vers le nord", "plein nord", "au nord", "en direction du nord", "cap au nord"]
        south: ["vers le sud", "plein sud", "au sud", "en direction du sud", "cap au sud"]
        east: ["vers l'est", "plein est", "à l'est", "en direction de l'est", "cap à l'est"]
        west: ["vers l'ouest", "plein ouest", "à l'ouest", "en direction de l'ouest", "cap à l'ouest"]
        up: ["vers le haut", "tout droit vers le haut", "à la verticale vers le haut"]
        down: ["vers le bas", "tout droit vers le bas", "à la verticale vers le bas"]
    quantity:
      speed: {}
      altitude: {}
      # after the template's own "pendant": "pendant une durée de 2 minutes", "pendant encore 20 minutes"
      duration: {slot: ["{q}", "{q}", "{q}", "encore {q}", "une période de {q}", "une durée de {q}", "{q} au total"]}
      distance: {}

  hover:
    say:
      - "fais du surplace pendant {duration}"
      - "reste en vol stationnaire pendant {duration}"
      - "maintiens ta position pendant {duration}"
      - "reste en l'air pendant {duration}"
      - "fais du stationnaire[ à {altitude}] pendant {duration}"
      - "mets-toi en vol stationnaire à {altitude}"
      - "reste en stationnaire à une altitude de {altitude}[ pendant {duration}]"
      - "garde ta position pendant {duration}"
      - "reste où tu es pendant {duration}"
      - "reste immobile pendant {duration}"
      - "vol stationnaire"
      - "tiens ta position"
      - "fais du surplace"
      - "continue ton vol stationnaire à {altitude} pendant {duration}"
      - "reste suspendu au même endroit pendant {duration}"
      - "attends en l'air pendant {duration}"
      - "puis attends là-haut pendant {duration}"
      - "stationne là pendant {duration}"
      - "reste sur place pendant {duration}"
      - "reste là pendant {duration}"
      - "reste immobile à cette hauteur pendant {duration}"
      - "ne bouge pas pendant {duration}"
      - "patiente en l'air pendant {duration}"
      - "restez en vol stationnaire pendant {duration}"
      - "ne bougez plus pendant {duration}"
      - "rester en stationnaire[ à {altitude}] pendant {duration}"
      - "garde la position"
      - "stationnaire à {altitude} pendant {duration}"
    quantity:
      duration: {slot: ["{q}", "{q}", "{q}", "encore {q}", "une période de {q}", "une durée de {q}", "{q} au total"]}
      altitude: {}

  rotate:
    say:
      - "tourne {is_clockwise} de {angle}[ à {angular_velocity}]"
      - "tourne {is_clockwise} de {angle} à une vitesse angulaire de {angular_velocity}"
      - "pivote {is_clockwise} de {angle}"
      - "fais un mouvement de lacet {is_clockwise} de {angle}[ à {angular_velocity}]"
      - "tourne de {angle} {is_clockwise}[ à {angular_velocity}]"
      - "tourne {is_clockwise}"
      - "fais une rotation de {angle} {is_clockwise}"
      - "tourne {is_clockwise} de {angle} avec une vitesse angulaire de {angular_velocity}"
      - "fais un virage de {angle} {is_clockwise}"
      - "tourne de {angle}"
      - "pivote {is_clockwise}"
      - "pivote sur toi-même {is_clockwise}"
      - "tournez {is_clockwise} de {angle}"
      - "pivoter {is_clockwise} de {angle}[ à {angular_velocity}]"
      - "tourne sur place {is_clockwise} de {angle}"
      - "effectue une rotation {is_clockwise}"
      - "fais pivoter le drone de {angle} {is_clockwise}"
    words:
      is_clockwise:
        "true": ["à droite", "vers la droite", "sur la droite", "dans le sens horaire",
                 "dans le sens des aiguilles d'une montre"]
        "false": ["à gauche", "vers la gauche", "sur la gauche", "dans le sens antihoraire",
                  "dans le sens inverse des aiguilles d'une montre"]
    quantity:
      angle: {}
      angular_velocity: {}

  land:
    say: ["atterris", "atterris maintenant", "pose-toi", "posez-vous", "atterrissez", "atterrir",
          "pose-toi sur la zone d'atterrissage", "atterris au point {location}", "pose-toi au point {location}",
          "atterris aux coordonnées {location}", "redescends et atterris", "atterris en douceur",
          "pose-toi sur la plateforme d'atterrissage", "effectue un atterrissage", "retourne au sol",
          "procède à l'atterrissage", "atterrissage", "pose-toi aux coordonnées {location}",
          "atterrissez au point {location}", "reviens au sol", "pose-toi doucement"]

phrasing:
  # A prefix comes before any form of the verb, an imperative ("roule") as often as an infinitive
  # ("rouler"): none that calls for the infinitive ("peux-tu", "veuillez": "veuillez repars")
  prefix: ["s'il te plaît, ", "s'il vous plaît, ", "drone, ", "hé drone, ", "eh le drone, ", "maintenant, ",
           "ok, ", "d'accord, ", "allez, ", "bon, ", "alors, ", "drone, s'il te plaît, "]
  suffix: [" s'il te plaît", " s'il vous plaît", " maintenant", ", merci", " tout de suite", " immédiatement"]
  joiners: [", puis ", " et ensuite ", " et ", ", ", ". Ensuite, ", ". Après ça, ", "; ", ", ensuite ",
            " puis ", ", et puis "]
  first: ["d'abord ", "d'abord, ", "tout d'abord, ", "pour commencer, "]
  last: [", enfin ", ". Enfin, ", " et enfin ", ", et pour finir "]
  # {a} and {b} are whole steps; French has no gerund for "after {a_ing}" ("après avoir" needs a participle)
  after: ["{a}, et une fois que c'est fait, {b}", "{b}, mais d'abord {a}", "{a} d'abord, et {b} ensuite",
          "{b}, mais avant ça, {a}", "{a}, et seulement après, {b}", "{a}, et dès que c'est fait, {b}"]
  outside:
    - prends des photos aériennes
    - filme une vidéo de la zone
    - largue la charge utile
    - vole en cercle
    - fais un tonneau
    - fais un looping
    - scanne la zone à la recherche de personnes
    - vole en zigzag
    - inspecte le pont
    - pulvérise le champ
    - compte les vaches
    - allume ta caméra
    - fais clignoter tes lumières
    - livre le colis
    - lance l'enregistrement
    - cherche des survivants
    - cartographie la zone
    - enchaîne les loopings pendant {time}
    - fais des tonneaux pendant {time}
    - tourne en rond pendant {time}
    - dessine un huit dans le ciel pendant 30 secondes
    - fais des acrobaties pendant une minute
    - zigzague à gauche et à droite pendant {time}
    - fais deux fois le tour du bâtiment
    - tourne autour de la tour à {length}
    - prends une photo toutes les {time}
    - enregistre une vidéo pendant {time}
    - largue un repère tous les {length}
    - filme la rivière pendant {time} à {speed}
    - survole la foule
    - suis-moi
  nothing:
    - jusqu'à quelle hauteur tu peux voler ?
    - quel est ton niveau de batterie ?
    - bonjour
    - il y a du vent aujourd'hui ?
    - joli vol
    - où es-tu ?
    - tu m'entends ?
    - merci, c'était super
    - combien de temps tu peux voler ?
    - salut le drone
    - bravo, beau pilotage
    - quelle est ta vitesse maximale ?
  repeat: ["{n} fois", "{n} fois de suite", "{n} fois d'affilée", "et fais-le {n} fois", "{n} fois s'il te plaît",
           "{n} fois, s'il vous plaît", "à {n} reprises", "{n} fois en tout"]
  again: [", et refais-le", ". Refais-le", ", puis répète ça", ", et encore une fois", ". Recommence",
          ", puis refais la même chose", " et puis une fois de plus", ", et rebelote", ". Encore une fois"]
  correction: ["non attends, ", "en fait, ", "je veux dire ", "pardon, ", "oublie ça, ", "non, plutôt ",
               "oups, je voulais dire ", "attends, non, ", "correction : ", "désolé, je voulais dire ",
               "euh non, ", "non non, ", "au temps pour moi, "]
  fillers: [euh, heu, bah, ben, bon, alors, genre, en fait, du coup, hum, enfin, bref]
  misheard: ["vers|vert", "vert|vers", "cent|sans", "sans|cent", "deux|de", "de|deux", "mètres|mettre",
             "mettre|mètres", "mètre|maître", "à|a", "a|à", "sept|cette", "cette|sept",
             "vingt|vin", "dix|dis", "ou|où", "où|ou", "droite|droit", "mille|mile",
             "haut|eau", "cinq|saint"]
