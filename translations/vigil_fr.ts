<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
<context>
    <name>VpRows</name>
    <message>
        <source>tracks</source>
        <translation>voies</translation>
    </message>
    <message>
        <source>horizontal</source>
        <translation>horizontal</translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>vertical</translation>
    </message>
    <message>
        <source>secondary</source>
        <translation>secondaire</translation>
    </message>
    <message>
        <source>at infinity, direction %1° from horizontal</source>
        <translation>à l’infini, direction %1° par rapport à l’horizontale</translation>
    </message>
    <message>
        <source>(%1, %2) px</source>
        <translation>(%1, %2) px</translation>
    </message>
    <message>
        <source>%1, outside the picture</source>
        <translation>%1, hors de l’image</translation>
    </message>
    <message numerus="yes">
        <source>%n line(s)</source>
        <translation>
            <numerusform>%n ligne</numerusform>
            <numerusform>%n lignes</numerusform>
        </translation>
    </message>
    <message>
        <source>Secondary: not part of the Manhattan frame (stairs, escalators, a turned wall)</source>
        <translation>Secondaire : hors du repère de Manhattan (escaliers, escalators, mur tourné)</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>cannot create a temporary folder: %1</source>
        <translation>impossible de créer un dossier temporaire&#xa0;: %1</translation>
    </message>
    <message>
        <source>the review screen showed no incident within %1 s</source>
        <translation>l&apos;écran de revue n&apos;a montré aucun incident en %1&#xa0;s</translation>
    </message>
    <message>
        <source>demo incidents: %1</source>
        <translation>incidents de démonstration&#xa0;: %1</translation>
    </message>
    <message>
        <source>cannot write the screenshot %1</source>
        <translation>impossible d&apos;écrire la capture d&apos;écran %1</translation>
    </message>
    <message>
        <source>--view review with --screenshot needs --demo (a scripted run has nobody to log in)</source>
        <translation>--view review avec --screenshot demande --demo (une exécution scriptée n&apos;a personne pour se connecter)</translation>
    </message>
    <message>
        <source>incidents cannot be raised: %1</source>
        <translation>impossible de déclarer des incidents&#xa0;: %1</translation>
    </message>
    <message>
        <source>platform edge</source>
        <translation>bord du quai</translation>
    </message>
    <message>
        <source>the commissioning screen was not ready within %1 s</source>
        <translation>l&apos;écran de mise en service n&apos;était pas prêt en %1&#xa0;s</translation>
    </message>
    <message>
        <source>--view commissioning with --screenshot needs --demo (a scripted run has nobody to log in)</source>
        <translation>--view commissioning avec --screenshot demande --demo (une exécution scriptée n&apos;a personne pour se connecter)</translation>
    </message>
    <message>
        <source>the demo users have no admin</source>
        <translation>les utilisateurs de démonstration n&apos;ont pas d&apos;administrateur</translation>
    </message>
    <message>
        <source>the users window listed no user within %1 s</source>
        <translation>la fenêtre des utilisateurs n&apos;a listé aucun utilisateur en %1 s</translation>
    </message>
    <message>
        <source>--view users with --screenshot needs --demo (a scripted run has nobody to log in)</source>
        <translation>--view users avec --screenshot demande --demo (une exécution scriptée n&apos;a personne pour se connecter)</translation>
    </message>
    <message>
        <source>cannot log in as %1: %2</source>
        <translation>connexion impossible en tant que %1 : %2</translation>
    </message>
    <message>
        <source>no new incident was listed within %1 s</source>
        <translation>aucun nouvel incident listé en %1 s</translation>
    </message>
</context>
<context>
    <name>vigil::Functionality</name>
    <message>
        <source>a seat</source>
        <translation>un siège</translation>
    </message>
    <message>
        <source>someone sits on the bench</source>
        <translation>quelqu&apos;un s&apos;assoit sur le banc</translation>
    </message>
    <message>
        <source>a bag is placed on the bench</source>
        <translation>un sac est posé sur le banc</translation>
    </message>
    <message>
        <source>someone is lying on the bench</source>
        <translation>quelqu&apos;un est allongé sur le banc</translation>
    </message>
    <message>
        <source>someone stands up on the bench</source>
        <translation>quelqu&apos;un se tient debout sur le banc</translation>
    </message>
    <message>
        <source>a bag is abandoned on the bench</source>
        <translation>un sac est abandonné sur le banc</translation>
    </message>
    <message>
        <source>shelter from rain and wind while waiting</source>
        <translation>abri contre la pluie et le vent pendant l&apos;attente</translation>
    </message>
    <message>
        <source>people wait inside the shelter</source>
        <translation>des personnes attendent dans l&apos;abri</translation>
    </message>
    <message>
        <source>someone climbs on the shelter</source>
        <translation>quelqu&apos;un grimpe sur l&apos;abri</translation>
    </message>
    <message>
        <source>a bag is abandoned in the shelter</source>
        <translation>un sac est abandonné dans l&apos;abri</translation>
    </message>
    <message>
        <source>someone stays in the shelter long after the trains have gone</source>
        <translation>quelqu&apos;un reste dans l&apos;abri longtemps après le départ des trains</translation>
    </message>
    <message>
        <source>a bin for litter</source>
        <translation>une poubelle pour les déchets</translation>
    </message>
    <message>
        <source>someone throws litter into the dustbin</source>
        <translation>quelqu&apos;un jette des déchets dans la poubelle</translation>
    </message>
    <message>
        <source>a bag or parcel is left beside or inside the dustbin</source>
        <translation>un sac ou un colis est laissé à côté ou dans la poubelle</translation>
    </message>
    <message>
        <source>someone searches the dustbin</source>
        <translation>quelqu&apos;un fouille la poubelle</translation>
    </message>
    <message>
        <source>a blade for cutting</source>
        <translation>une lame pour couper</translation>
    </message>
    <message>
        <source>a knife is held or shown on the platform</source>
        <translation>un couteau est tenu ou montré sur le quai</translation>
    </message>
    <message>
        <source>protection from rain</source>
        <translation>protection contre la pluie</translation>
    </message>
    <message>
        <source>an umbrella is carried folded or held open in the rain</source>
        <translation>un parapluie est porté replié ou tenu ouvert sous la pluie</translation>
    </message>
    <message>
        <source>an umbrella is brandished like a weapon</source>
        <translation>un parapluie est brandi comme une arme</translation>
    </message>
</context>
<context>
    <name>vigil::gui::AnalysisCloudDock</name>
    <message>
        <source>3D view</source>
        <translation>Vue 3D</translation>
    </message>
    <message>
        <source>&amp;3D view panel</source>
        <translation>Panneau de vue &amp;3D</translation>
    </message>
    <message>
        <source>Analyse a region (Illuminate and analyse) to see its points and normals in 3D.</source>
        <translation>Analysez une région (Éclairer et analyser) pour voir ses points et ses normales en 3D.</translation>
    </message>
    <message numerus="yes">
        <source>Points from the depth sensor (%n reading(s), item at %1 m); needles: the photometric normals.</source>
        <translation>
            <numerusform>Points du capteur de profondeur (%n mesure, objet à %1&#xa0;m)&#xa0;; aiguilles&#xa0;: les normales photométriques.</numerusform>
            <numerusform>Points du capteur de profondeur (%n mesures, objet à %1&#xa0;m)&#xa0;; aiguilles&#xa0;: les normales photométriques.</numerusform>
        </translation>
    </message>
    <message>
        <source>No depth: the region drawn on a plane facing the camera at %1 m (the analysis&apos; distance); needles: the photometric normals.</source>
        <translation>Sans profondeur&#xa0;: la région dessinée sur un plan face à la caméra à %1&#xa0;m (la distance de l&apos;analyse)&#xa0;; aiguilles&#xa0;: les normales photométriques.</translation>
    </message>
    <message>
        <source>This build has no 3D view (built without VTK).</source>
        <translation>Cette version n&apos;a pas de vue 3D (compilée sans VTK).</translation>
    </message>
</context>
<context>
    <name>vigil::gui::AnalysisController</name>
    <message>
        <source>&amp;Illuminate &amp;&amp; analyse</source>
        <translation>É&amp;clairer et analyser</translation>
    </message>
    <message>
        <source>Illuminate &amp;&amp; analyse (Ctrl+I, or Space on the camera picture): cycle the lights and compute the normals in the region</source>
        <translation>Éclairer et analyser (Ctrl+I, ou Espace sur l&apos;image de la caméra)&#xa0;: allumer les éclairages tour à tour et calculer les normales dans la région</translation>
    </message>
    <message>
        <source>Cycle the lights and compute the normals inside the region</source>
        <translation>Allumer les éclairages tour à tour et calculer les normales dans la région</translation>
    </message>
    <message>
        <source>&amp;Cancel analysis</source>
        <translation>A&amp;nnuler l&apos;analyse</translation>
    </message>
    <message>
        <source>&amp;Raise incident</source>
        <translation>Déclarer un &amp;incident</translation>
    </message>
    <message>
        <source>Draw a region on the camera first</source>
        <translation>Tracez d&apos;abord une région sur l&apos;image de la caméra</translation>
    </message>
    <message>
        <source>Another camera is being made live: draw the region on its picture</source>
        <translation>Une autre caméra passe en direct : tracez la région sur son image</translation>
    </message>
    <message>
        <source>Region %1 × %2 at (%3, %4) · %5 % valid · capture %6 ms, normals %7 ms</source>
        <translation>Région %1 × %2 en (%3, %4) · %5&#xa0;% valides · acquisition %6&#xa0;ms, normales %7&#xa0;ms</translation>
    </message>
    <message>
        <source>No profile: too few measured pixels across the item.</source>
        <translation>Pas de profil&#xa0;: trop peu de pixels mesurés en travers de l&apos;objet.</translation>
    </message>
    <message>
        <source>Analysis done: %1 % of the region measured</source>
        <translation>Analyse terminée&#xa0;: %1&#xa0;% de la région mesurée</translation>
    </message>
    <message>
        <source>Incident #%1 raised</source>
        <translation>Incident n°&#xa0;%1 déclaré</translation>
    </message>
    <message>
        <source>Incident not raised: %1</source>
        <translation>Incident non déclaré&#xa0;: %1</translation>
    </message>
    <message>
        <source>Raise incident (Ctrl+R): log in first</source>
        <translation>Déclarer un incident (Ctrl+R)&#xa0;: connectez-vous d&apos;abord</translation>
    </message>
    <message>
        <source>Raise incident (Ctrl+R): store this analysis in the incident log as %1</source>
        <translation>Déclarer un incident (Ctrl+R)&#xa0;: enregistrer cette analyse dans le journal des incidents en tant que %1</translation>
    </message>
    <message>
        <source>Storing the incident…</source>
        <translation>Enregistrement de l&apos;incident…</translation>
    </message>
    <message>
        <source>Not raised: %1</source>
        <translation>Non déclaré&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>vigil::gui::AnalysisRun</name>
    <message>
        <source>the region lies outside the camera picture</source>
        <translation>la région est en dehors de l&apos;image de la caméra</translation>
    </message>
    <message>
        <source>Capturing… %1 %</source>
        <translation>Acquisition… %1&#xa0;%</translation>
    </message>
    <message>
        <source>Capturing…</source>
        <translation>Acquisition…</translation>
    </message>
    <message>
        <source>Analysis cancelled</source>
        <translation>Analyse annulée</translation>
    </message>
    <message>
        <source>Computing the normals…</source>
        <translation>Calcul des normales…</translation>
    </message>
    <message>
        <source>Capture failed: %1</source>
        <translation>Échec de l&apos;acquisition&#xa0;: %1</translation>
    </message>
    <message>
        <source>Analysis failed: %1</source>
        <translation>Échec de l&apos;analyse&#xa0;: %1</translation>
    </message>
    <message>
        <source>Done</source>
        <translation>Terminé</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>annulée</translation>
    </message>
    <message>
        <source>no usable object tree: %1</source>
        <translation>aucun arbre d&apos;objets utilisable : %1</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CalibrationTab</name>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <source>tracks</source>
        <translation>voies</translation>
    </message>
    <message>
        <source>horizontal</source>
        <translation>horizontal</translation>
    </message>
    <message>
        <source>vertical</source>
        <translation>vertical</translation>
    </message>
    <message>
        <source>other</source>
        <translation>autre</translation>
    </message>
    <message>
        <source>Detect the vanishing points on the Vanishing points tab (or take a picture here), tick two or three of orthogonal directions and calibrate. Then give the scale: the camera height, or a known length on the floor. The ruler measures on the floor and upwards. A still at the camera&apos;s full resolution (Open picture on the Vanishing points tab) gives a more precise focal length than a live frame.</source>
        <translation>Détectez les points de fuite dans l&apos;onglet Points de fuite (ou prenez une image ici), cochez-en deux ou trois de directions orthogonales et étalonnez. Donnez ensuite l&apos;échelle : la hauteur de la caméra ou une longueur connue au sol. La règle mesure au sol et en hauteur. Une image fixe à la pleine résolution de la caméra (Ouvrir une image dans l&apos;onglet Points de fuite) donne une focale plus précise qu&apos;une image en direct.</translation>
    </message>
    <message>
        <source>Take &amp;picture</source>
        <translation>&amp;Prendre l&apos;image</translation>
    </message>
    <message>
        <source>Accepted vanishing points</source>
        <translation>Points de fuite acceptés</translation>
    </message>
    <message>
        <source>&amp;Calibrate from the ticked points</source>
        <translation>&amp;Étalonner avec les points cochés</translation>
    </message>
    <message>
        <source>Your lines&apos; point as:</source>
        <translation>Point de vos lignes comme :</translation>
    </message>
    <message>
        <source>Add to the &amp;list</source>
        <translation>Ajouter à la &amp;liste</translation>
    </message>
    <message>
        <source>The point where the lines you drew on the Vanishing points tab meet, ticked instead of the detection of that direction</source>
        <translation>Le point où se rencontrent les lignes tracées dans l&apos;onglet Points de fuite, coché à la place de la détection de cette direction</translation>
    </message>
    <message>
        <source>Metric scale</source>
        <translation>Échelle métrique</translation>
    </message>
    <message>
        <source>Camera &amp;height above the floor:</source>
        <translation>&amp;Hauteur de la caméra au-dessus du sol :</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <source>&amp;Known length on the floor:</source>
        <translation>Longueur &amp;connue au sol :</translation>
    </message>
    <message>
        <source>&amp;Scale from the known length</source>
        <translation>Échelle d&apos;après la longueur &amp;connue</translation>
    </message>
    <message>
        <source>Choose Known length below, click both ends of it on the floor, enter its metres</source>
        <translation>Choisissez Longueur connue ci-dessous, cliquez ses deux extrémités au sol, saisissez ses mètres</translation>
    </message>
    <message>
        <source>Ruler</source>
        <translation>Règle</translation>
    </message>
    <message>
        <source>&amp;Floor distance (two floor points)</source>
        <translation>Distance au &amp;sol (deux points du sol)</translation>
    </message>
    <message>
        <source>H&amp;eight (a floor point, then the point above it)</source>
        <translation>H&amp;auteur (un point du sol, puis le point au-dessus)</translation>
    </message>
    <message>
        <source>Known &amp;length (both ends on the floor)</source>
        <translation>Longueur co&amp;nnue (ses deux extrémités au sol)</translation>
    </message>
    <message>
        <source>Clear &amp;measurements</source>
        <translation>Effacer les &amp;mesures</translation>
    </message>
    <message>
        <source>&amp;Accept calibration</source>
        <translation>&amp;Accepter l&apos;étalonnage</translation>
    </message>
    <message>
        <source>Put this calibration into the camera&apos;s configuration (undoable until the station is saved)</source>
        <translation>Mettre cet étalonnage dans la configuration de la caméra (annulable jusqu&apos;à l&apos;enregistrement de la station)</translation>
    </message>
    <message>
        <source>The stored calibration does not fit this picture: %1</source>
        <translation>L&apos;étalonnage enregistré ne convient pas à cette image : %1</translation>
    </message>
    <message>
        <source>No live frame yet</source>
        <translation>Pas encore d&apos;image en direct</translation>
    </message>
    <message>
        <source>The picture must be an 8-bit colour image</source>
        <translation>L&apos;image doit être une image couleur 8 bits</translation>
    </message>
    <message>
        <source>%1 (your lines)</source>
        <translation>%1 (vos lignes)</translation>
    </message>
    <message>
        <source>%1: at infinity (no focal length from it)</source>
        <translation>%1 : à l&apos;infini (aucune focale d&apos;après lui)</translation>
    </message>
    <message>
        <source>%1 at (%2, %3)</source>
        <translation>%1 en (%2, %3)</translation>
    </message>
    <message>
        <source>No point of your lines: draw two or more lines on the Vanishing points tab that meet in the picture&apos;s plane</source>
        <translation>Pas de point de vos lignes : tracez dans l&apos;onglet Points de fuite deux lignes ou plus qui se rencontrent dans le plan de l&apos;image</translation>
    </message>
    <message>
        <source>No picture yet: detect the vanishing points first</source>
        <translation>Pas encore d&apos;image : détectez d&apos;abord les points de fuite</translation>
    </message>
    <message>
        <source>Refused: %1</source>
        <translation>Refusé : %1</translation>
    </message>
    <message>
        <source>Not calibrated. No vanishing points yet.</source>
        <translation>Non étalonnée. Pas encore de points de fuite.</translation>
    </message>
    <message>
        <source>Not calibrated. Tick two or three vanishing points and calibrate.</source>
        <translation>Non étalonnée. Cochez deux ou trois points de fuite et étalonnez.</translation>
    </message>
    <message>
        <source>Stored calibration.</source>
        <translation>Étalonnage enregistré.</translation>
    </message>
    <message>
        <source>Focal length %1 px, principal point (%2, %3); the camera looks %4° down, rolled %5°.</source>
        <translation>Focale %1 px, point principal (%2, %3) ; la caméra regarde %4° vers le bas, roulis %5°.</translation>
    </message>
    <message>
        <source>The three directions miss a right angle by %1°.</source>
        <translation>Les trois directions s&apos;écartent de l&apos;angle droit de %1°.</translation>
    </message>
    <message>
        <source>The horizon is outside the picture.</source>
        <translation>L&apos;horizon est hors de l&apos;image.</translation>
    </message>
    <message>
        <source>This picture is only %1 px wide: a still at the camera&apos;s full resolution gives a more precise focal length.</source>
        <translation>Cette image n&apos;a que %1 px de large : une image fixe à la pleine résolution de la caméra donne une focale plus précise.</translation>
    </message>
    <message>
        <source>Camera %1 above the floor.</source>
        <translation>Caméra à %1 au-dessus du sol.</translation>
    </message>
    <message>
        <source>No metric scale yet: enter the camera height or measure a known length.</source>
        <translation>Pas encore d&apos;échelle métrique : saisissez la hauteur de la caméra ou mesurez une longueur connue.</translation>
    </message>
    <message>
        <source>Calibrate first: the known length is measured on the calibrated floor</source>
        <translation>Étalonnez d&apos;abord : la longueur connue se mesure sur le sol étalonné</translation>
    </message>
    <message>
        <source>known: %1</source>
        <translation>connue : %1</translation>
    </message>
    <message>
        <source>Enter the known length&apos;s metres and scale from it.</source>
        <translation>Saisissez les mètres de la longueur connue et calculez l&apos;échelle.</translation>
    </message>
    <message>
        <source>Click two points on the picture to measure.</source>
        <translation>Cliquez deux points sur l&apos;image pour mesurer.</translation>
    </message>
    <message>
        <source>No metric scale: enter the camera height or measure a known length first.</source>
        <translation>Pas d&apos;échelle métrique : saisissez d&apos;abord la hauteur de la caméra ou mesurez une longueur connue.</translation>
    </message>
    <message>
        <source>Not calibrated: calibrate from the vanishing points first.</source>
        <translation>Non étalonnée : étalonnez d&apos;abord avec les points de fuite.</translation>
    </message>
    <message>
        <source>Height: %1 above the floor.</source>
        <translation>Hauteur : %1 au-dessus du sol.</translation>
    </message>
    <message>
        <source>Floor distance: %1.</source>
        <translation>Distance au sol : %1.</translation>
    </message>
    <message>
        <source>no floor</source>
        <translation>pas de sol</translation>
    </message>
    <message>
        <source>Not measured: %1</source>
        <translation>Non mesuré : %1</translation>
    </message>
    <message>
        <source>Calibrate, then click both ends of a known length on the floor (Known length)</source>
        <translation>Étalonnez, puis cliquez les deux extrémités d&apos;une longueur connue au sol (Longueur connue)</translation>
    </message>
    <message>
        <source>No scale from the known length: %1</source>
        <translation>Pas d&apos;échelle d&apos;après la longueur connue : %1</translation>
    </message>
    <message>
        <source>Nothing to accept: calibrate on a picture first</source>
        <translation>Rien à accepter : étalonnez d&apos;abord sur une image</translation>
    </message>
    <message>
        <source>No station is open for this camera</source>
        <translation>Aucune station n&apos;est ouverte pour cette caméra</translation>
    </message>
    <message>
        <source>No technician: a calibration is accepted by a logged-in technician</source>
        <translation>Aucun technicien : un étalonnage est accepté par un technicien connecté</translation>
    </message>
    <message>
        <source>calibration of %1</source>
        <translation>étalonnage de %1</translation>
    </message>
    <message>
        <source>Accepted into the station (save the station to keep it).</source>
        <translation>Accepté dans la station (enregistrez la station pour le garder).</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CameraLightsTab</name>
    <message>
        <source>simulated scene</source>
        <translation>scène simulée</translation>
    </message>
    <message>
        <source>simulated seed</source>
        <translation>graine simulée</translation>
    </message>
    <message>
        <source>USB camera index</source>
        <translation>numéro de caméra USB</translation>
    </message>
    <message>
        <source>source location</source>
        <translation>emplacement de la source</translation>
    </message>
    <message>
        <source>Image folder</source>
        <translation>Dossier d&apos;images</translation>
    </message>
    <message>
        <source>Video file</source>
        <translation>Fichier vidéo</translation>
    </message>
    <message>
        <source>frame rate</source>
        <translation>cadence</translation>
    </message>
    <message>
        <source>lights</source>
        <translation>éclairages</translation>
    </message>
    <message>
        <source>relay board</source>
        <translation>carte relais</translation>
    </message>
    <message>
        <source>Relay test failed: %1</source>
        <translation>Échec du test du relais : %1</translation>
    </message>
    <message>
        <source>settle time</source>
        <translation>temps de stabilisation</translation>
    </message>
    <message>
        <source>watchdog</source>
        <translation>chien de garde</translation>
    </message>
    <message>
        <source>aim distance</source>
        <translation>distance de visée</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Simulated camera</source>
        <translation>Caméra simulée</translation>
    </message>
    <message>
        <source>USB camera</source>
        <translation>Caméra USB</translation>
    </message>
    <message>
        <source>Network stream (RTSP or HTTP URL)</source>
        <translation>Flux réseau (URL RTSP ou HTTP)</translation>
    </message>
    <message>
        <source>&amp;Source:</source>
        <translation>&amp;Source :</translation>
    </message>
    <message>
        <source>Scene:</source>
        <translation>Scène&#xa0;:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Graine&#xa0;:</translation>
    </message>
    <message>
        <source>Camera index:</source>
        <translation>Numéro de caméra :</translation>
    </message>
    <message>
        <source>Location:</source>
        <translation>Emplacement :</translation>
    </message>
    <message>
        <source>Frame rate:</source>
        <translation>Cadence&#xa0;:</translation>
    </message>
    <message>
        <source>rtsp://camera/stream, a file or a folder</source>
        <translation>rtsp://camera/flux, un fichier ou un dossier</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Parcourir…</translation>
    </message>
    <message>
        <source> fps</source>
        <translation> im/s</translation>
    </message>
    <message>
        <source>&amp;Test camera</source>
        <translation>&amp;Tester la caméra</translation>
    </message>
    <message>
        <source>Open the camera for two seconds (no lights) and count its frames</source>
        <translation>Ouvrir la caméra deux secondes (sans éclairage) et compter ses images</translation>
    </message>
    <message>
        <source>Lights</source>
        <translation>Éclairages</translation>
    </message>
    <message>
        <source>Simulated lights</source>
        <translation>Éclairages simulés</translation>
    </message>
    <message>
        <source>Relay board (dcttech USB)</source>
        <translation>Carte relais (USB dcttech)</translation>
    </message>
    <message>
        <source>No lights</source>
        <translation>Pas d&apos;éclairage</translation>
    </message>
    <message>
        <source>&amp;Find relay boards</source>
        <translation>&amp;Chercher les cartes relais</translation>
    </message>
    <message>
        <source>Relay</source>
        <translation>Relais</translation>
    </message>
    <message>
        <source>Position x</source>
        <translation>Position x</translation>
    </message>
    <message>
        <source>Position y</source>
        <translation>Position y</translation>
    </message>
    <message>
        <source>Position z</source>
        <translation>Position z</translation>
    </message>
    <message>
        <source>Aim x</source>
        <translation>Visée x</translation>
    </message>
    <message>
        <source>Aim y</source>
        <translation>Visée y</translation>
    </message>
    <message>
        <source>Aim z</source>
        <translation>Visée z</translation>
    </message>
    <message>
        <source>Metres in the camera&apos;s frame: x right, y up, z towards the viewer (in front of the camera is negative z)</source>
        <translation>Mètres dans le repère de la caméra : x à droite, y en haut, z vers l&apos;observateur (devant la caméra, z est négatif)</translation>
    </message>
    <message>
        <source>&amp;Add light</source>
        <translation>&amp;Ajouter un éclairage</translation>
    </message>
    <message>
        <source>Remove last light</source>
        <translation>Retirer le dernier éclairage</translation>
    </message>
    <message>
        <source>Timing</source>
        <translation>Temporisation</translation>
    </message>
    <message>
        <source>S&amp;ettle time:</source>
        <translation>Temps de &amp;stabilisation :</translation>
    </message>
    <message>
        <source>&amp;Watchdog (longest a light stays on):</source>
        <translation>&amp;Chien de garde (durée maximale allumée) :</translation>
    </message>
    <message>
        <source>Lights&apos; aim &amp;distance:</source>
        <translation>&amp;Distance de visée des éclairages :</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>inconnue</translation>
    </message>
    <message>
        <source>No search for relay boards yet.</source>
        <translation>Pas encore de recherche de cartes relais.</translation>
    </message>
    <message>
        <source>source</source>
        <translation>source</translation>
    </message>
    <message>
        <source>No station is open for this camera.</source>
        <translation>Aucune station n&apos;est ouverte pour cette caméra.</translation>
    </message>
    <message>
        <source>Light %1</source>
        <translation>Éclairage %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <source>light %1 relay</source>
        <translation>relais de l&apos;éclairage %1</translation>
    </message>
    <message>
        <source>light %1 position</source>
        <translation>position de l&apos;éclairage %1</translation>
    </message>
    <message>
        <source>light %1 aim</source>
        <translation>visée de l&apos;éclairage %1</translation>
    </message>
    <message>
        <source>add light</source>
        <translation>ajout d&apos;un éclairage</translation>
    </message>
    <message>
        <source>remove light</source>
        <translation>retrait d&apos;un éclairage</translation>
    </message>
    <message>
        <source>Opening %1…</source>
        <translation>Ouverture de %1…</translation>
    </message>
    <message>
        <source>The camera does not answer: %1</source>
        <translation>La caméra ne répond pas : %1</translation>
    </message>
    <message>
        <source>%1 frames in %2 s, %3 fps, %4×%5, %6 outage(s).</source>
        <translation>%1 images en %2 s, %3 im/s, %4×%5, %6 coupure(s).</translation>
    </message>
    <message>
        <source>Looking for relay boards…</source>
        <translation>Recherche des cartes relais…</translation>
    </message>
    <message numerus="yes">
        <source>%1 (%n relay(s), at %2)</source>
        <translation>
            <numerusform>%1 (%n relais, en %2)</numerusform>
            <numerusform>%1 (%n relais, en %2)</numerusform>
        </translation>
    </message>
    <message>
        <source>No relay board can be searched for: %1</source>
        <translation>Impossible de chercher des cartes relais : %1</translation>
    </message>
    <message numerus="yes">
        <source>%n relay board(s) found.</source>
        <translation>
            <numerusform>%n carte relais trouvée.</numerusform>
            <numerusform>%n cartes relais trouvées.</numerusform>
        </translation>
    </message>
    <message>
        <source>Test relay %1</source>
        <translation>Tester le relais %1</translation>
    </message>
    <message>
        <source>Switch relay %1 on for a second, then off</source>
        <translation>Allumer le relais %1 une seconde, puis l&apos;éteindre</translation>
    </message>
    <message>
        <source>Relay %1 of %2 switched on and off.</source>
        <translation>Relais %1 de %2 allumé puis éteint.</translation>
    </message>
    <message>
        <source>Switching each light several times…</source>
        <translation>Chaque projecteur est allumé et éteint plusieurs fois…</translation>
    </message>
    <message>
        <source>Calibrate &amp;timing</source>
        <translation>Étalonner le &amp;délai</translation>
    </message>
    <message>
        <source>Switch each light several times, find the first frame that shows it (cameras and streams deliver late) and set the settle time from that with a margin</source>
        <translation>Allumer chaque projecteur plusieurs fois, trouver la première image qui le montre (caméras et flux livrent en retard) et en déduire le temps de stabilisation, avec une marge</translation>
    </message>
    <message>
        <source>Calibrate timing failed: %1</source>
        <translation>Échec de l’étalonnage du délai : %1</translation>
    </message>
    <message>
        <source>Each light shows %1 frame(s) after its switch; settle time set to %2 ms.</source>
        <translation>Chaque projecteur apparaît %1 image(s) après sa commutation ; temps de stabilisation réglé à %2 ms.</translation>
    </message>
    <message>
        <source>The lights show up to %1 frame(s) after their switch, not always the same; settle time set to %2 ms for the slowest.</source>
        <translation>Les projecteurs apparaissent jusqu’à %1 image(s) après leur commutation, pas toujours autant ; temps de stabilisation réglé à %2 ms pour le plus lent.</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CameraSwitcher</name>
    <message>
        <source>waiting for a preview</source>
        <translation>en attente d&apos;un aperçu</translation>
    </message>
    <message>
        <source>preview</source>
        <translation>aperçu</translation>
    </message>
    <message>
        <source>An analysis is running: pick the camera again once it has finished</source>
        <translation>Une analyse est en cours : choisissez la caméra à nouveau une fois terminée</translation>
    </message>
    <message>
        <source>Switching to %1…</source>
        <translation>Passage à %1…</translation>
    </message>
    <message>
        <source>The camera stays: %1</source>
        <translation>La caméra reste la même : %1</translation>
    </message>
    <message>
        <source>no preview</source>
        <translation>pas d&apos;aperçu</translation>
    </message>
    <message>
        <source>Live c&amp;amera</source>
        <translation>C&amp;améra en direct</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Caméras</translation>
    </message>
    <message>
        <source>&amp;Cameras strip</source>
        <translation>&amp;Bande des caméras</translation>
    </message>
    <message>
        <source>Camera &amp;%1: %2</source>
        <translation>Caméra &amp;%1 : %2</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>en panne&#xa0;: %1</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>connexion…</translation>
    </message>
    <message>
        <source>no picture yet</source>
        <translation>pas encore d&apos;image</translation>
    </message>
    <message>
        <source>OK · %1 fps</source>
        <translation>OK · %1 i/s</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CaptureWorker</name>
    <message>
        <source>the camera is not running</source>
        <translation>la caméra ne fonctionne pas</translation>
    </message>
    <message>
        <source>the lights are cycling for the live normals: switch Live normals off to control them by hand</source>
        <translation>les éclairages alternent pour les normales en direct&#xa0;: désactivez Normales en direct pour les commander à la main</translation>
    </message>
    <message>
        <source>this camera has no lights</source>
        <translation>cette caméra n’a pas de projecteurs</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CommandLine</name>
    <message>
        <source>Print the version and exit.</source>
        <translation>Affiche la version et quitte.</translation>
    </message>
    <message>
        <source>Language of the interface: fr or en (default: the system&apos;s language).</source>
        <translation>Langue de l&apos;interface&#xa0;: fr ou en (par défaut&#xa0;: celle du système).</translation>
    </message>
    <message>
        <source>language</source>
        <translation>langue</translation>
    </message>
    <message>
        <source>Simulated scene: station, board, knife, umbrella or furniture (default: station).</source>
        <translation>Scène simulée&#xa0;: station, board, knife, umbrella ou furniture (par défaut&#xa0;: station).</translation>
    </message>
    <message>
        <source>scene</source>
        <translation>scène</translation>
    </message>
    <message>
        <source>Seed of the simulated scene (default: 1).</source>
        <translation>Graine de la scène simulée (par défaut&#xa0;: 1).</translation>
    </message>
    <message>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <source>Start, wait for the first camera frames, save the whole window to FILE (PNG) and exit.</source>
        <translation>Démarre, attend les premières images de la caméra, enregistre toute la fenêtre dans FICHIER (PNG) et quitte.</translation>
    </message>
    <message>
        <source>FILE</source>
        <translation>FICHIER</translation>
    </message>
    <message>
        <source>With --screenshot: give up after SECONDS without a camera frame (default: 30).</source>
        <translation>Avec --screenshot&#xa0;: abandonne après SECONDES sans image de la caméra (par défaut&#xa0;: 30).</translation>
    </message>
    <message>
        <source>SECONDS</source>
        <translation>SECONDES</translation>
    </message>
    <message>
        <source>Vigil, the CCTV control room workstation: the live camera, its lights and the analyses.</source>
        <translation>Vigil, le poste opérateur des salles de vidéosurveillance&#xa0;: la caméra en direct, ses éclairages et les analyses.</translation>
    </message>
    <message>
        <source>unexpected argument &apos;%1&apos; (see --help)</source>
        <translation>argument inattendu «&#xa0;%1&#xa0;» (voir --help)</translation>
    </message>
    <message>
        <source>unknown language &apos;%1&apos;: use fr or en</source>
        <translation>langue inconnue «&#xa0;%1&#xa0;»&#xa0;: utilisez fr ou en</translation>
    </message>
    <message>
        <source>unknown scene &apos;%1&apos;: use station, board, knife, umbrella or furniture</source>
        <translation>scène inconnue «&#xa0;%1&#xa0;»&#xa0;: utilisez station, board, knife, umbrella ou furniture</translation>
    </message>
    <message>
        <source>the seed must be a whole number from 0 to 4294967295, not &apos;%1&apos;</source>
        <translation>la graine doit être un entier de 0 à 4294967295, et non «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>--screenshot needs a file name</source>
        <translation>--screenshot demande un nom de fichier</translation>
    </message>
    <message>
        <source>the time-out must be from 1 to 3600 seconds, not &apos;%1&apos;</source>
        <translation>le délai doit être compris entre 1 et 3600 secondes, et non «&#xa0;%1&#xa0;»</translation>
    </message>
    <message>
        <source>Place the region on the held item of the simulated scene and run Illuminate &amp; analyse; with --screenshot, save the window once the result is shown.</source>
        <translation>Place la région sur l&apos;objet tenu dans la scène simulée et lance Éclairer et analyser&#xa0;; avec --screenshot, enregistre la fenêtre une fois le résultat affiché.</translation>
    </message>
    <message>
        <source>screen</source>
        <translation>écran</translation>
    </message>
    <message>
        <source>The screen to show: operator (default), review (the supervisor&apos;s incident review; with --demo as the demo supervisor on demo incidents), commissioning (the technician&apos;s zones and VP check; with --demo on a rendered station picture) or users (the admin&apos;s users window; with --demo on the demo users).</source>
        <translation>L&apos;écran à afficher&#xa0;: operator (par défaut), review (la revue des incidents du superviseur&#xa0;; avec --demo, en superviseur de démonstration sur des incidents de démonstration), commissioning (les zones et la vérification des points de fuite du technicien&#xa0;; avec --demo, sur une image rendue de la station) ou users (la fenêtre des utilisateurs de l&apos;administrateur&#xa0;; avec --demo, sur les utilisateurs de démonstration).</translation>
    </message>
    <message>
        <source>unknown view &apos;%1&apos; (operator, review, commissioning or users)</source>
        <translation>vue «&#xa0;%1&#xa0;» inconnue (operator, review, commissioning ou users)</translation>
    </message>
    <message>
        <source>Open the station configuration FILE (its cameras, lights and calibration). Without it: the last station opened, else the built-in simulated station (--scene, --seed).</source>
        <translation>Ouvrir la configuration de station FICHIER (ses caméras, projecteurs et calibrage). Sans elle : la dernière station ouverte, sinon la station simulée intégrée (--scene, --seed).</translation>
    </message>
    <message>
        <source>--station needs a file</source>
        <translation>--station demande un fichier</translation>
    </message>
    <message>
        <source>With --screenshot: log in to the incident log (the setting incidents/database) as NAME, the password in the environment variable VIGIL_PASSWORD.</source>
        <translation>Avec --screenshot : se connecter au journal des incidents (le réglage incidents/database) en tant que NOM, le mot de passe dans la variable d&apos;environnement VIGIL_PASSWORD.</translation>
    </message>
    <message>
        <source>NAME</source>
        <translation>NOM</translation>
    </message>
    <message>
        <source>With --demo: raise the analysed item as an incident; with --screenshot, save the window once it is raised.</source>
        <translation>Avec --demo : signaler l&apos;objet analysé comme incident ; avec --screenshot, enregistrer la fenêtre une fois l&apos;incident signalé.</translation>
    </message>
    <message>
        <source>With --view review --screenshot: save the window once an incident committed after the review opened is listed and shown (the live review of a server log).</source>
        <translation>Avec --view review --screenshot : enregistrer la fenêtre une fois qu&apos;un incident validé après l&apos;ouverture de la revue est listé et affiché (la revue en direct d&apos;un journal sur serveur).</translation>
    </message>
    <message>
        <source>--user needs a name and --screenshot (a person at the workstation logs in)</source>
        <translation>--user demande un nom et --screenshot (une personne au poste se connecte)</translation>
    </message>
    <message>
        <source>--raise needs --demo (the demo&apos;s analysis is what is raised)</source>
        <translation>--raise demande --demo (c&apos;est l&apos;analyse de la démo qui est signalée)</translation>
    </message>
    <message>
        <source>--wait-new needs --view review, --screenshot and --user</source>
        <translation>--wait-new demande --view review, --screenshot et --user</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CommissioningRoute</name>
    <message>
        <source>the commissioning window is open for this camera: close it first</source>
        <translation>la fenêtre de mise en service est ouverte pour cette caméra : fermez-la d&apos;abord</translation>
    </message>
</context>
<context>
    <name>vigil::gui::CommissioningWindow</name>
    <message>
        <source>Danger &amp;zones</source>
        <translation>&amp;Zones de danger</translation>
    </message>
    <message>
        <source>&amp;Vanishing points</source>
        <translation>Points de &amp;fuite</translation>
    </message>
    <message>
        <source>Vigil — commissioning</source>
        <translation>Vigil — mise en service</translation>
    </message>
    <message>
        <source>Vigil — commissioning %1</source>
        <translation>Vigil — mise en service %1</translation>
    </message>
    <message>
        <source>&amp;Camera &amp;&amp; lights</source>
        <translation>&amp;Caméra et éclairages</translation>
    </message>
    <message>
        <source>Ca&amp;libration</source>
        <translation>É&amp;talonnage</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Annuler</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rétablir</translation>
    </message>
    <message>
        <source>&amp;Save station</source>
        <translation>&amp;Enregistrer la station</translation>
    </message>
    <message>
        <source>Write the station file; every change goes into the audit trail</source>
        <translation>Écrire le fichier de la station ; chaque modification entre dans la piste d&apos;audit</translation>
    </message>
    <message>
        <source>Saved %1.</source>
        <translation>%1 enregistré.</translation>
    </message>
    <message>
        <source>Undo %1</source>
        <translation>Annuler : %1</translation>
    </message>
    <message>
        <source>Redo %1</source>
        <translation>Rétablir : %1</translation>
    </message>
    <message>
        <source>No station file open: the calibration cannot be stored.</source>
        <translation>Aucun fichier de station ouvert : l&apos;étalonnage ne peut pas être enregistré.</translation>
    </message>
    <message numerus="yes">
        <source>%n unsaved change(s) to the station.</source>
        <translation>
            <numerusform>%n modification non enregistrée de la station.</numerusform>
            <numerusform>%n modifications non enregistrées de la station.</numerusform>
        </translation>
    </message>
    <message>
        <source>The station is saved.</source>
        <translation>La station est enregistrée.</translation>
    </message>
    <message>
        <source>&amp;Depth</source>
        <translation>&amp;Profondeur</translation>
    </message>
    <message>
        <source>This camera has no depth sensor in the station file.</source>
        <translation>Cette caméra n’a pas de capteur de profondeur dans le fichier de station.</translation>
    </message>
    <message>
        <source>The depth sensor cannot be opened: %1</source>
        <translation>Le capteur de profondeur ne peut pas être ouvert : %1</translation>
    </message>
    <message>
        <source>The station file now names the zones file %1.</source>
        <translation>Le fichier de la station nomme désormais le fichier de zones %1.</translation>
    </message>
</context>
<context>
    <name>vigil::gui::DepthTab</name>
    <message>
        <source>The depth camera&apos;s cloud, coloured by plane, with each region&apos;s outline and each plane&apos;s normal. Left drag turns the view, right drag moves it, the wheel zooms.</source>
        <translation>Le nuage de la caméra de profondeur, coloré par plan, avec le contour de chaque région et la normale de chaque plan. Glisser avec le bouton gauche tourne la vue, avec le bouton droit la déplace, la molette zoome.</translation>
    </message>
    <message>
        <source>&amp;Capture depth</source>
        <translation>&amp;Capturer la profondeur</translation>
    </message>
    <message>
        <source>From the ca&amp;mera</source>
        <translation>Depuis la ca&amp;méra</translation>
    </message>
    <message>
        <source>From the &amp;top</source>
        <translation>Vue de &amp;dessus</translation>
    </message>
    <message>
        <source>From the &amp;side</source>
        <translation>Vue de c&amp;ôté</translation>
    </message>
    <message>
        <source>This build has no 3D view (VTK was not found); the planes are listed on the right.</source>
        <translation>Cette version n&apos;a pas de vue 3D (VTK introuvable) ; les plans sont listés à droite.</translation>
    </message>
    <message>
        <source>This camera has no depth sensor.</source>
        <translation>Cette caméra n&apos;a pas de capteur de profondeur.</translation>
    </message>
    <message>
        <source>No depth frame yet: capture one.</source>
        <translation>Pas encore d&apos;image de profondeur : capturez-en une.</translation>
    </message>
    <message>
        <source>&lt;b&gt;No depth:&lt;/b&gt; %1.</source>
        <translation>&lt;b&gt;Pas de profondeur :&lt;/b&gt; %1.</translation>
    </message>
    <message>
        <source>The colour analysis goes on without depth.</source>
        <translation>L&apos;analyse couleur continue sans la profondeur.</translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;%n plane(s)&lt;/b&gt; in %1 points:</source>
        <translation>
            <numerusform>&lt;b&gt;%n plan&lt;/b&gt; dans %1 points :</numerusform>
            <numerusform>&lt;b&gt;%n plans&lt;/b&gt; dans %1 points :</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; plane %2: %3 points, %n region(s), %4 m from the depth camera</source>
        <translation>
            <numerusform>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; plan %2 : %3 points, %n région, à %4 m de la caméra de profondeur</numerusform>
            <numerusform>&lt;span style=&quot;color:%1&quot;&gt;■&lt;/span&gt; plan %2 : %3 points, %n régions, à %4 m de la caméra de profondeur</numerusform>
        </translation>
    </message>
    <message>
        <source>No VPs of the colour camera to check the planes against (run the VP check first).</source>
        <translation>Aucun point de fuite de la caméra couleur pour vérifier les plans (faites d&apos;abord la vérification des points de fuite).</translation>
    </message>
    <message>
        <source>VP or calibration suspect</source>
        <translation>Point de fuite ou calibration suspect</translation>
    </message>
    <message>
        <source>No floor plane found: no camera height.</source>
        <translation>Aucun plan de sol trouvé : pas de hauteur de caméra.</translation>
    </message>
    <message>
        <source>Floor (plane %1) against the vertical VP: %2</source>
        <translation>Sol (plan %1) contre le point de fuite vertical : %2</translation>
    </message>
    <message>
        <source>Wall (plane %1) against VP %2: %3, %4 off vertical</source>
        <translation>Mur (plan %1) contre le point de fuite %2 : %3, %4 hors de la verticale</translation>
    </message>
    <message>
        <source>Wall (plane %1): %2 off vertical, no horizontal VP</source>
        <translation>Mur (plan %1) : %2 hors de la verticale, aucun point de fuite horizontal</translation>
    </message>
    <message>
        <source>&lt;b&gt;Camera height above the floor: %1 m&lt;/b&gt; (the calibration&apos;s metric scale)</source>
        <translation>&lt;b&gt;Hauteur de la caméra au-dessus du sol : %1 m&lt;/b&gt; (l&apos;échelle métrique de la calibration)</translation>
    </message>
</context>
<context>
    <name>vigil::gui::EnhanceCapture</name>
    <message>
        <source>Enhancing the frames…</source>
        <translation>Amélioration des images…</translation>
    </message>
    <message>
        <source>Taking frame 1 of %1…</source>
        <translation>Prise de l’image 1 sur %1…</translation>
    </message>
    <message>
        <source>The camera&apos;s frame size changed from %1×%2 to %3×%4 during the capture</source>
        <translation>La taille des images de la caméra est passée de %1×%2 à %3×%4 pendant la prise</translation>
    </message>
    <message>
        <source>Frame %1 of %2 taken, next in %3 s…</source>
        <translation>Image %1 sur %2 prise, la suivante dans %3 s…</translation>
    </message>
    <message>
        <source>The camera stopped: no frame for %1 s (%2 of %3 frames taken)</source>
        <translation>La caméra s’est arrêtée : aucune image depuis %1 s (%2 images prises sur %3)</translation>
    </message>
    <message>
        <source>The enhancement failed: %1</source>
        <translation>L’amélioration a échoué : %1</translation>
    </message>
</context>
<context>
    <name>vigil::gui::FrameStudies</name>
    <message>
        <source>no camera picture yet for the vanishing points</source>
        <translation>pas encore d&apos;image de la caméra pour les points de fuite</translation>
    </message>
    <message>
        <source>vanishing points: %1</source>
        <translation>points de fuite&#xa0;: %1</translation>
    </message>
    <message>
        <source>no camera picture yet for the colour clusters</source>
        <translation>pas encore d&apos;image de la caméra pour les groupes de couleurs</translation>
    </message>
    <message>
        <source>colour clusters: %1</source>
        <translation>groupes de couleurs&#xa0;: %1</translation>
    </message>
</context>
<context>
    <name>vigil::gui::IncidentRecorder</name>
    <message>
        <source>Offline: the incident server cannot be reached; incident kept as #%1 in the local spool, forwarded at the next login with the server back.</source>
        <translation>Hors ligne : le serveur d’incidents est injoignable ; incident conservé sous le n° %1 dans la file locale, transmis à la prochaine connexion, le serveur revenu.</translation>
    </message>
    <message>
        <source>cannot create the folder %1</source>
        <translation>impossible de créer le dossier %1</translation>
    </message>
    <message>
        <source>log in to raise incidents</source>
        <translation>connectez-vous pour déclarer des incidents</translation>
    </message>
    <message>
        <source>an incident is being stored; try again in a moment</source>
        <translation>un incident est en cours d&apos;enregistrement&#xa0;; réessayez dans un instant</translation>
    </message>
    <message>
        <source>no analysis to raise: run Illuminate &amp; analyse first</source>
        <translation>aucune analyse à déclarer&#xa0;: lancez d&apos;abord Éclairer et analyser</translation>
    </message>
    <message>
        <source>camera event not logged (%1 %2): %3</source>
        <translation>événement de caméra non journalisé (%1 %2) : %3</translation>
    </message>
</context>
<context>
    <name>vigil::gui::IncidentTableModel</name>
    <message>
        <source>new</source>
        <translation>nouveau</translation>
    </message>
    <message>
        <source>reviewed</source>
        <translation>revu</translation>
    </message>
    <message>
        <source>escalated</source>
        <translation>transmis</translation>
    </message>
    <message>
        <source>knife</source>
        <translation>couteau</translation>
    </message>
    <message>
        <source>umbrella</source>
        <translation>parapluie</translation>
    </message>
    <message>
        <source>uncertain</source>
        <translation>incertain</translation>
    </message>
    <message>
        <source>hold</source>
        <translation>conservation</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>N°</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>Heure (UTC)</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>Confidence</source>
        <translation>Confiance</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Revue</translation>
    </message>
    <message>
        <source>Hold</source>
        <translation>Conservation</translation>
    </message>
    <message>
        <source>Raised by</source>
        <translation>Déclaré par</translation>
    </message>
</context>
<context>
    <name>vigil::gui::LiveNormalsDock</name>
    <message>
        <source>%1 maps/s</source>
        <translation>%1 cartes/s</translation>
    </message>
    <message>
        <source>— maps/s</source>
        <translation>— cartes/s</translation>
    </message>
    <message>
        <source>Live · region %1 × %2 · %3 % valid · %4 · solve %5 ms</source>
        <translation>Direct · région %1 × %2 · %3&#xa0;% valides · %4 · calcul %5&#xa0;ms</translation>
    </message>
    <message>
        <source>Live normals: %1</source>
        <translation>Normales en direct&#xa0;: %1</translation>
    </message>
    <message>
        <source>Live normals</source>
        <translation>Normales en direct</translation>
    </message>
    <message>
        <source>L&amp;ive normals panel</source>
        <translation>Panneau Normales en d&amp;irect</translation>
    </message>
    <message>
        <source>&amp;Live normals</source>
        <translation>Normales en &amp;direct</translation>
    </message>
    <message>
        <source>Live normals (Ctrl+L): cycle the lights while a region is set and show its normal maps live</source>
        <translation>Normales en direct (Ctrl+L)&#xa0;: alterner les éclairages tant qu&apos;une région est tracée et afficher ses cartes de normales en direct</translation>
    </message>
    <message>
        <source>Cycle the lights and show the region&apos;s normals live</source>
        <translation>Alterner les éclairages et afficher les normales de la région en direct</translation>
    </message>
    <message>
        <source>&amp;Needles of the live normals</source>
        <translation>&amp;Aiguilles des normales en direct</translation>
    </message>
    <message>
        <source>Live normals: draw a region on the camera (Live normals on, Ctrl+L).</source>
        <translation>Normales en direct&#xa0;: tracez une région sur la caméra (Normales en direct activées, Ctrl+L).</translation>
    </message>
    <message>
        <source>Live normals: cycling the lights…</source>
        <translation>Normales en direct&#xa0;: alternance des éclairages…</translation>
    </message>
</context>
<context>
    <name>vigil::gui::LockCover</name>
    <message>
        <source>Workstation locked</source>
        <translation>Poste verrouillé</translation>
    </message>
    <message>
        <source>Log in to see the cameras and incidents.</source>
        <translation>Connectez-vous pour voir les caméras et les incidents.</translation>
    </message>
    <message>
        <source>Locked by %1. Their password unlocks it; another user may log in.</source>
        <translation>Verrouillé par %1. Son mot de passe le déverrouille&#xa0;; un autre utilisateur peut se connecter.</translation>
    </message>
</context>
<context>
    <name>vigil::gui::LoginWindow</name>
    <message>
        <source>operator</source>
        <translation>opérateur</translation>
    </message>
    <message>
        <source>technician</source>
        <translation>technicien</translation>
    </message>
    <message>
        <source>supervisor</source>
        <translation>superviseur</translation>
    </message>
    <message>
        <source>admin</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <source>Vigil — log in</source>
        <translation>Vigil — connexion</translation>
    </message>
    <message>
        <source>Log in to the Vigil workstation</source>
        <translation>Connectez-vous au poste Vigil</translation>
    </message>
    <message>
        <source>&amp;User</source>
        <translation>&amp;Utilisateur</translation>
    </message>
    <message>
        <source>&amp;Password</source>
        <translation>&amp;Mot de passe</translation>
    </message>
    <message>
        <source>&amp;Log in</source>
        <translation>Se &amp;connecter</translation>
    </message>
    <message>
        <source>I have noted these passwords</source>
        <translation>J&apos;ai noté ces mots de passe</translation>
    </message>
    <message>
        <source>&lt;b&gt;First run: the simulated station&apos;s users were created.&lt;/b&gt; Note these passwords now; they are shown this once only.</source>
        <translation>&lt;b&gt;Premier démarrage&#xa0;: les utilisateurs de la station simulée ont été créés.&lt;/b&gt; Notez ces mots de passe maintenant&#xa0;; ils ne sont affichés que cette fois.</translation>
    </message>
    <message>
        <source>Enter your user name.</source>
        <translation>Saisissez votre nom d&apos;utilisateur.</translation>
    </message>
    <message>
        <source>Checking…</source>
        <translation>Vérification…</translation>
    </message>
</context>
<context>
    <name>vigil::gui::MainWindow</name>
    <message>
        <source>simulated station</source>
        <translation>station simulée</translation>
    </message>
    <message>
        <source>station</source>
        <translation>quai de gare</translation>
    </message>
    <message>
        <source>board</source>
        <translation>planche d&apos;essai</translation>
    </message>
    <message>
        <source>knife</source>
        <translation>couteau</translation>
    </message>
    <message>
        <source>umbrella</source>
        <translation>parapluie</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Fichier</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Affichage</translation>
    </message>
    <message>
        <source>&amp;Lights</source>
        <translation>É&amp;clairages</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Aid&amp;e</translation>
    </message>
    <message>
        <source>Save &amp;screenshot…</source>
        <translation>&amp;Enregistrer une capture d&apos;écran…</translation>
    </message>
    <message>
        <source>Save a picture of the whole window</source>
        <translation>Enregistrer une image de toute la fenêtre</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quitter</translation>
    </message>
    <message>
        <source>Switch the lights off and quit</source>
        <translation>Éteindre les éclairages et quitter</translation>
    </message>
    <message>
        <source>&amp;Full screen</source>
        <translation>&amp;Plein écran</translation>
    </message>
    <message>
        <source>&amp;All off</source>
        <translation>&amp;Tout éteindre</translation>
    </message>
    <message>
        <source>Switch every light off</source>
        <translation>Éteindre tous les éclairages</translation>
    </message>
    <message>
        <source>&amp;About Vigil</source>
        <translation>À &amp;propos de Vigil</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>À propos de &amp;Qt</translation>
    </message>
    <message>
        <source>Lights</source>
        <translation>Éclairages</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>Station</translation>
    </message>
    <message>
        <source>&amp;Lights panel</source>
        <translation>Panneau &amp;Éclairages</translation>
    </message>
    <message>
        <source>&amp;Station panel</source>
        <translation>Panneau &amp;Station</translation>
    </message>
    <message>
        <source>Vigil — %1</source>
        <translation>Vigil — %1</translation>
    </message>
    <message>
        <source>Vigil</source>
        <translation>Vigil</translation>
    </message>
    <message>
        <source>Light &amp;%1</source>
        <translation>Éclairage &amp;%1</translation>
    </message>
    <message>
        <source>Lights: %1</source>
        <translation>Éclairages&#xa0;: %1</translation>
    </message>
    <message>
        <source>Connected to %1</source>
        <translation>Connecté&#xa0;: %1</translation>
    </message>
    <message>
        <source>Camera failed: %1</source>
        <translation>Panne de la caméra&#xa0;: %1</translation>
    </message>
    <message>
        <source>cannot write the screenshot to %1: %2</source>
        <translation>impossible d&apos;écrire la capture d&apos;écran dans %1&#xa0;: %2</translation>
    </message>
    <message>
        <source>Save screenshot</source>
        <translation>Enregistrer une capture d&apos;écran</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Images PNG (*.png)</translation>
    </message>
    <message>
        <source>Screenshot saved to %1</source>
        <translation>Capture d&apos;écran enregistrée dans %1</translation>
    </message>
    <message>
        <source>About Vigil</source>
        <translation>À propos de Vigil</translation>
    </message>
    <message>
        <source>&lt;h3&gt;Vigil %1&lt;/h3&gt;&lt;p&gt;The CCTV control room workstation: the live camera, its lights and, soon, the analyses of what people carry.&lt;/p&gt;&lt;p&gt;Connected to: %2&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Vigil %1&lt;/h3&gt;&lt;p&gt;Le poste opérateur des salles de vidéosurveillance&#xa0;: la caméra en direct, ses éclairages et, bientôt, l&apos;analyse de ce que portent les personnes.&lt;/p&gt;&lt;p&gt;Connecté à&#xa0;: %2&lt;/p&gt;</translation>
    </message>
    <message>
        <source>nothing</source>
        <translation>rien</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>É&amp;dition</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation>A&amp;nalyse</translation>
    </message>
    <message>
        <source>&amp;Undo region change</source>
        <translation>&amp;Annuler la modification de la région</translation>
    </message>
    <message>
        <source>&amp;Redo region change</source>
        <translation>&amp;Rétablir la modification de la région</translation>
    </message>
    <message>
        <source>&amp;Clear region</source>
        <translation>&amp;Effacer la région</translation>
    </message>
    <message>
        <source>&amp;Fit picture</source>
        <translation>&amp;Ajuster l&apos;image</translation>
    </message>
    <message>
        <source>Show the whole camera picture (zoom with the wheel or + and -, pan with the middle button)</source>
        <translation>Afficher toute l&apos;image de la caméra (zoom avec la molette ou + et -, déplacement avec le bouton du milieu)</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>Opérateur</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>&amp;Verdict panel</source>
        <translation>Panneau &amp;Verdict</translation>
    </message>
    <message>
        <source>The simulated scene holds no item to analyse</source>
        <translation>La scène simulée ne contient aucun objet à analyser</translation>
    </message>
    <message>
        <source>Go to the camera &amp;picture</source>
        <translation>Aller à l&apos;image de la &amp;caméra</translation>
    </message>
    <message>
        <source>Go to the zone &amp;alarms</source>
        <translation>Aller aux a&amp;larmes de zone</translation>
    </message>
    <message>
        <source>Analysis maps</source>
        <translation>Cartes d&apos;analyse</translation>
    </message>
    <message>
        <source>&amp;Overlays</source>
        <translation>S&amp;uperpositions</translation>
    </message>
    <message>
        <source>Zone alarms</source>
        <translation>Alarmes de zone</translation>
    </message>
    <message>
        <source>&amp;Zone alarms panel</source>
        <translation>Panneau Alarmes de &amp;zone</translation>
    </message>
    <message>
        <source>A&amp;nalysis maps panel</source>
        <translation>Panneau Cartes d&apos;a&amp;nalyse</translation>
    </message>
    <message>
        <source>simulated station (platform %1)</source>
        <translation>station simulée (quai %1)</translation>
    </message>
    <message>
        <source>&amp;Open station…</source>
        <translation>&amp;Ouvrir une station…</translation>
    </message>
    <message>
        <source>Open another station configuration (its cameras, lights and calibration)</source>
        <translation>Ouvrir une autre configuration de station (ses caméras, projecteurs et calibrage)</translation>
    </message>
    <message>
        <source>Camera health</source>
        <translation>État des caméras</translation>
    </message>
    <message>
        <source>Camera &amp;health panel</source>
        <translation>Panneau é&amp;tat des caméras</translation>
    </message>
</context>
<context>
    <name>vigil::gui::OpenStation</name>
    <message>
        <source>Open station</source>
        <translation>Ouvrir une station</translation>
    </message>
    <message>
        <source>Station files (*.json);;All files (*)</source>
        <translation>Fichiers de station (*.json);;Tous les fichiers (*)</translation>
    </message>
    <message numerus="yes">
        <source>Vigil starts again on this station (%n camera(s)): the lights go off and you log in again.</source>
        <translation>
            <numerusform>Vigil redémarre sur cette station (%n caméra) : les projecteurs s’éteignent et vous vous reconnectez.</numerusform>
            <numerusform>Vigil redémarre sur cette station (%n caméras) : les projecteurs s’éteignent et vous vous reconnectez.</numerusform>
        </translation>
    </message>
    <message>
        <source>Cameras that cannot run:</source>
        <translation>Caméras qui ne peuvent pas fonctionner :</translation>
    </message>
    <message>
        <source>Vigil could not start again; the station opens at the next start.</source>
        <translation>Vigil n’a pas pu redémarrer ; la station s’ouvrira au prochain démarrage.</translation>
    </message>
</context>
<context>
    <name>vigil::gui::ReviewWindow</name>
    <message>
        <source>Cannot read the incident log: %1</source>
        <translation>Impossible de lire le journal des incidents&#xa0;: %1</translation>
    </message>
    <message>
        <source>Vigil — incident review (%1)</source>
        <translation>Vigil — revue des incidents (%1)</translation>
    </message>
    <message>
        <source>Reading the incident log…</source>
        <translation>Lecture du journal des incidents…</translation>
    </message>
    <message numerus="yes">
        <source>%n incident(s) match · F5 refresh · Ctrl+F filters · Ctrl+L list · Ctrl+N note</source>
        <translation>
            <numerusform>%n incident correspond · F5 actualiser · Ctrl+F filtres · Ctrl+L liste · Ctrl+N note</numerusform>
            <numerusform>%n incidents correspondent · F5 actualiser · Ctrl+F filtres · Ctrl+L liste · Ctrl+N note</numerusform>
        </translation>
    </message>
    <message>
        <source>The previous change is still being stored; try again in a moment</source>
        <translation>La modification précédente est encore en cours d&apos;enregistrement&#xa0;; réessayez dans un instant</translation>
    </message>
    <message>
        <source>Export incident %1: evidence file</source>
        <translation>Exporter l&apos;incident %1&#xa0;: fichier de preuve</translation>
    </message>
    <message>
        <source>Vigil evidence (*.sqlite)</source>
        <translation>Preuve Vigil (*.sqlite)</translation>
    </message>
    <message>
        <source>Exporting incident %1…</source>
        <translation>Export de l&apos;incident %1…</translation>
    </message>
    <message>
        <source>Writing the signed evidence file…</source>
        <translation>Écriture du fichier de preuve signé…</translation>
    </message>
    <message>
        <source>Evidence file %1 written</source>
        <translation>Fichier de preuve %1 écrit</translation>
    </message>
    <message>
        <source>Writing the PDF report…</source>
        <translation>Écriture du rapport PDF…</translation>
    </message>
    <message>
        <source>Evidence file %1 and report %2 written (manifest %3)</source>
        <translation>Fichier de preuve %1 et rapport %2 écrits (manifeste %3)</translation>
    </message>
    <message>
        <source>Export failed: %1</source>
        <translation>Échec de l&apos;export&#xa0;: %1</translation>
    </message>
    <message>
        <source>Rotate the station key</source>
        <translation>Changer la clé du poste</translation>
    </message>
    <message>
        <source>A new key will sign every later export. The exports signed so far keep verifying, named as signed by a retired key of this station. Tell the recipients the new fingerprint.

Rotate the station key now?</source>
        <translation>Une nouvelle clé signera chaque export à venir. Les exports déjà signés restent vérifiables et sont indiqués comme signés par une ancienne clé de ce poste. Communiquez la nouvelle empreinte aux destinataires.

Changer la clé du poste maintenant&#xa0;?</translation>
    </message>
    <message>
        <source>Rotating the station key…</source>
        <translation>Changement de la clé du poste…</translation>
    </message>
    <message>
        <source>Station key rotated: the new key is %1, the retired one %2</source>
        <translation>Clé du poste changée&#xa0;: la nouvelle clé est %1, l’ancienne %2</translation>
    </message>
    <message>
        <source>The station key was not rotated: %1</source>
        <translation>La clé du poste n’a pas été changée&#xa0;: %1</translation>
    </message>
    <message>
        <source>&amp;Evidence</source>
        <translation>&amp;Preuves</translation>
    </message>
    <message>
        <source>&amp;Rotate the station key…</source>
        <translation>&amp;Changer la clé du poste…</translation>
    </message>
</context>
<context>
    <name>vigil::gui::SceneOverlays</name>
    <message>
        <source>yellow band</source>
        <translation>bande jaune</translation>
    </message>
    <message>
        <source>band colour</source>
        <translation>couleur de la bande</translation>
    </message>
    <message>
        <source>&amp;Vanishing points and horizon</source>
        <translation>Points de &amp;fuite et horizon</translation>
    </message>
    <message>
        <source>Show the vanishing points, their support lines and the horizon (found again every few seconds)</source>
        <translation>Afficher les points de fuite, leurs droites d&apos;appui et l&apos;horizon (recalculés toutes les quelques secondes)</translation>
    </message>
    <message>
        <source>Colour &amp;clusters</source>
        <translation>&amp;Groupes de couleurs</translation>
    </message>
    <message>
        <source>Tint the picture with its fuzzy C-means colour clusters</source>
        <translation>Teinter l&apos;image selon ses groupes de couleurs (C-moyennes floues)</translation>
    </message>
    <message>
        <source>&amp;Danger zones</source>
        <translation>Zones de &amp;danger</translation>
    </message>
    <message>
        <source>Show the danger zones, red while someone stands in one (the alarms run either way)</source>
        <translation>Afficher les zones de danger, en rouge tant que quelqu&apos;un s&apos;y trouve (les alarmes fonctionnent dans tous les cas)</translation>
    </message>
    <message>
        <source>&amp;Refresh vanishing points and clusters</source>
        <translation>&amp;Recalculer points de fuite et groupes</translation>
    </message>
    <message>
        <source>Find the vanishing points and colour clusters of the current picture again</source>
        <translation>Recalculer les points de fuite et les groupes de couleurs de l&apos;image actuelle</translation>
    </message>
    <message>
        <source>Switch on the vanishing points or the colour clusters first (View &gt; Overlays)</source>
        <translation>Activez d&apos;abord les points de fuite ou les groupes de couleurs (Affichage &gt; Superpositions)</translation>
    </message>
    <message>
        <source>Overlays: %1</source>
        <translation>Superpositions&#xa0;: %1</translation>
    </message>
    <message>
        <source>ALARM %1: person %2 entered %3</source>
        <translation>ALARME %1&#xa0;: la personne %2 est entrée dans «&#xa0;%3&#xa0;»</translation>
    </message>
    <message>
        <source>Zones: —</source>
        <translation>Zones&#xa0;: —</translation>
    </message>
    <message>
        <source>Zones: learning</source>
        <translation>Zones&#xa0;: apprentissage</translation>
    </message>
    <message>
        <source>Zones: clear</source>
        <translation>Zones&#xa0;: libres</translation>
    </message>
    <message>
        <source>Zones: ALARM %1</source>
        <translation>Zones&#xa0;: ALARME %1</translation>
    </message>
</context>
<context>
    <name>vigil::gui::ScreenshotRun</name>
    <message>
        <source>cannot save the screenshot as %1: the name must end in .png</source>
        <translation>impossible d&apos;enregistrer la capture d&apos;écran sous %1&#xa0;: le nom doit se terminer par .png</translation>
    </message>
    <message>
        <source>cannot save the screenshot to %1: folder %2 does not exist</source>
        <translation>impossible d&apos;enregistrer la capture d&apos;écran dans %1&#xa0;: le dossier %2 n&apos;existe pas</translation>
    </message>
    <message>
        <source>cannot save the screenshot to %1: the file cannot be overwritten</source>
        <translation>impossible d&apos;enregistrer la capture d&apos;écran dans %1&#xa0;: le fichier ne peut pas être remplacé</translation>
    </message>
    <message>
        <source>cannot save the screenshot to %1: folder %2 is not writable</source>
        <translation>impossible d&apos;enregistrer la capture d&apos;écran dans %1&#xa0;: le dossier %2 n&apos;est pas accessible en écriture</translation>
    </message>
    <message numerus="yes">
        <source>no camera frame for %n second(s): screenshot not saved</source>
        <translation>
            <numerusform>aucune image de la caméra pendant %n seconde&#xa0;: capture d&apos;écran non enregistrée</numerusform>
            <numerusform>aucune image de la caméra pendant %n secondes&#xa0;: capture d&apos;écran non enregistrée</numerusform>
        </translation>
    </message>
    <message>
        <source>the camera failed (%1): screenshot not saved</source>
        <translation>la caméra est en panne (%1)&#xa0;: capture d&apos;écran non enregistrée</translation>
    </message>
    <message>
        <source>the analysis failed (see the screenshot)</source>
        <translation>l&apos;analyse a échoué (voir la capture d&apos;écran)</translation>
    </message>
    <message>
        <source>the incident was not stored in the log (see the screenshot)</source>
        <translation>l&apos;incident n&apos;a pas été enregistré dans le journal (voir la capture d&apos;écran)</translation>
    </message>
</context>
<context>
    <name>vigil::gui::SequencePanel</name>
    <message>
        <source>Test sequence</source>
        <translation>Séquence de test</translation>
    </message>
    <message>
        <source>Run &amp;test sequence</source>
        <translation>Lancer la séquence de &amp;test</translation>
    </message>
    <message>
        <source>All lights off, the ambient frame, then each light on alone with the settle time</source>
        <translation>Tous les éclairages éteints, l&apos;image ambiante, puis chaque éclairage seul allumé avec le temps de stabilisation</translation>
    </message>
    <message>
        <source>Not run yet.</source>
        <translation>Pas encore lancée.</translation>
    </message>
    <message>
        <source>Running the sequence on %1…</source>
        <translation>Séquence en cours sur %1…</translation>
    </message>
    <message>
        <source>The sequence failed (all lights off): %1</source>
        <translation>La séquence a échoué (tous les éclairages éteints) : %1</translation>
    </message>
    <message>
        <source>Ambient: level %1 in the region</source>
        <translation>Ambiante : niveau %1 dans la région</translation>
    </message>
    <message>
        <source>Light %1: %2%3 levels</source>
        <translation>Éclairage %1 : %2%3 niveaux</translation>
    </message>
    <message>
        <source>Sequence of %1 light(s) in %2 ms, settle time %3 ms; region %4×%5 at (%6, %7), drag on the ambient frame to choose another.</source>
        <translation>Séquence de %1 éclairage(s) en %2 ms, temps de stabilisation %3 ms ; région %4×%5 en (%6, %7), faites glisser sur l&apos;image ambiante pour en choisir une autre.</translation>
    </message>
    <message>
        <source>Light(s) %1 gave no visible rise: not switched, aimed elsewhere, or the settle time is too short for this camera.</source>
        <translation>Éclairage(s) %1 sans hausse visible : non commuté, visant ailleurs, ou temps de stabilisation trop court pour cette caméra.</translation>
    </message>
</context>
<context>
    <name>vigil::gui::SessionController</name>
    <message>
        <source>Offline: the incident server cannot be reached; incidents go to the local spool and are forwarded at the next login with the server back.</source>
        <translation>Hors ligne : le serveur d’incidents est injoignable ; les incidents vont dans la file locale et lui seront transmis à la prochaine connexion, le serveur revenu.</translation>
    </message>
    <message numerus="yes">
        <source>%n incident(s) recorded offline forwarded to the incident server.</source>
        <translation>
            <numerusform>%n incident enregistré hors ligne transmis au serveur d’incidents.</numerusform>
            <numerusform>%n incidents enregistrés hors ligne transmis au serveur d’incidents.</numerusform>
        </translation>
    </message>
    <message>
        <source>The local spool could not be forwarded: %1</source>
        <translation>La file locale n’a pas pu être transmise : %1</translation>
    </message>
    <message>
        <source>Locked after inactivity.</source>
        <translation>Verrouillé après inactivité.</translation>
    </message>
    <message>
        <source>&amp;Session</source>
        <translation>&amp;Session</translation>
    </message>
    <message>
        <source>&amp;Review incidents…</source>
        <translation>&amp;Revoir les incidents…</translation>
    </message>
    <message>
        <source>&amp;Users…</source>
        <translation>&amp;Utilisateurs…</translation>
    </message>
    <message>
        <source>&amp;Lock</source>
        <translation>&amp;Verrouiller</translation>
    </message>
    <message>
        <source>&amp;Commissioning…</source>
        <translation>&amp;Mise en service…</translation>
    </message>
    <message>
        <source>Lock &amp;after…</source>
        <translation>Verrouiller &amp;après…</translation>
    </message>
    <message>
        <source>Lock after</source>
        <translation>Verrouiller après</translation>
    </message>
    <message>
        <source>Minutes without input before the workstation locks (0: never):</source>
        <translation>Minutes sans saisie avant le verrouillage du poste (0&#xa0;: jamais)&#xa0;:</translation>
    </message>
    <message>
        <source>Locked by %1: their password unlocks the workstation.</source>
        <translation>Verrouillé par %1&#xa0;: son mot de passe déverrouille le poste.</translation>
    </message>
</context>
<context>
    <name>vigil::gui::StartupChecks</name>
    <message>
        <source>no data folder: neither XDG_DATA_HOME nor HOME gives one; set XDG_DATA_HOME to a writable folder</source>
        <translation>aucun dossier de données&#xa0;: ni XDG_DATA_HOME ni HOME n&apos;en donnent un&#xa0;; indiquez dans XDG_DATA_HOME un dossier accessible en écriture</translation>
    </message>
    <message>
        <source>no writable data folder: %1 cannot be created (the incident log, zones and commissioning logs live there); make it writable or set XDG_DATA_HOME</source>
        <translation>aucun dossier de données accessible en écriture&#xa0;: impossible de créer %1 (le journal des incidents, les zones et les journaux de mise en service s&apos;y trouvent)&#xa0;; rendez-le accessible en écriture ou définissez XDG_DATA_HOME</translation>
    </message>
    <message>
        <source>no writable data folder: %1 cannot be written (%2; the incident log, zones and commissioning logs live there); make it writable or set XDG_DATA_HOME</source>
        <translation>aucun dossier de données accessible en écriture&#xa0;: impossible d&apos;écrire dans %1 (%2&#xa0;; le journal des incidents, les zones et les journaux de mise en service s&apos;y trouvent)&#xa0;; rendez-le accessible en écriture ou définissez XDG_DATA_HOME</translation>
    </message>
    <message>
        <source>the settings file %1 is corrupt and cannot be set aside: move it away by hand</source>
        <translation>le fichier de réglages %1 est corrompu et ne peut pas être mis de côté&#xa0;: déplacez-le à la main</translation>
    </message>
    <message>
        <source>the settings file %1 was corrupt: set aside as %2; the default settings apply</source>
        <translation>le fichier de réglages %1 était corrompu&#xa0;: mis de côté sous le nom %2&#xa0;; les réglages par défaut s&apos;appliquent</translation>
    </message>
    <message>
        <source>Vigil cannot start</source>
        <translation>Vigil ne peut pas démarrer</translation>
    </message>
    <message>
        <source>Vigil settings</source>
        <translation>Réglages de Vigil</translation>
    </message>
</context>
<context>
    <name>vigil::gui::StationChoice</name>
    <message>
        <source>the last station opened cannot be used (%1): the built-in simulated station is open instead</source>
        <translation>la dernière station ouverte est inutilisable (%1) : la station simulée intégrée est ouverte à la place</translation>
    </message>
    <message>
        <source>the built-in station&apos;s file cannot be kept (%1): it is commissioned again at every start</source>
        <translation>le fichier de la station intégrée ne peut être conservé (%1) : elle est remise en service à chaque démarrage</translation>
    </message>
</context>
<context>
    <name>vigil::gui::StationDocument</name>
    <message>
        <source>The station was not saved: it has no file yet (use Save as)</source>
        <translation>La station n&apos;a pas été enregistrée : elle n&apos;a pas encore de fichier (utilisez Enregistrer sous)</translation>
    </message>
    <message>
        <source>The station was not saved: %1. Your changes are kept.</source>
        <translation>La station n&apos;a pas été enregistrée : %1. Vos modifications sont conservées.</translation>
    </message>
    <message numerus="yes">
        <source>The station was saved, but %n change(s) are not in the audit trail yet (%1); they are recorded with the next save.</source>
        <translation>
            <numerusform>La station est enregistrée, mais %n modification n&apos;est pas encore dans la piste d&apos;audit (%1) ; elle y sera inscrite au prochain enregistrement.</numerusform>
            <numerusform>La station est enregistrée, mais %n modifications ne sont pas encore dans la piste d&apos;audit (%1) ; elles y seront inscrites au prochain enregistrement.</numerusform>
        </translation>
    </message>
    <message>
        <source>zones file</source>
        <translation>fichier de zones</translation>
    </message>
</context>
<context>
    <name>vigil::gui::StatusFields</name>
    <message>
        <source>%1 fps</source>
        <translation>%1 i/s</translation>
    </message>
    <message>
        <source>— fps</source>
        <translation>— i/s</translation>
    </message>
    <message>
        <source>Frame %1</source>
        <translation>Image %1</translation>
    </message>
    <message>
        <source>Frame —</source>
        <translation>Image —</translation>
    </message>
    <message>
        <source>Camera: failed</source>
        <translation>Caméra&#xa0;: en panne</translation>
    </message>
    <message>
        <source>Camera: %1</source>
        <translation>Caméra&#xa0;: %1</translation>
    </message>
    <message>
        <source>Camera: connecting…</source>
        <translation>Caméra&#xa0;: connexion…</translation>
    </message>
    <message>
        <source>Lights: —</source>
        <translation>Éclairages&#xa0;: —</translation>
    </message>
    <message>
        <source>%1 on</source>
        <translation>%1 allumé</translation>
    </message>
    <message>
        <source>%1 off</source>
        <translation>%1 éteint</translation>
    </message>
    <message>
        <source>Lights: %1</source>
        <translation>Éclairages&#xa0;: %1</translation>
    </message>
    <message>
        <source>Camera: %1 (uncalibrated)</source>
        <translation>Caméra : %1 (non calibrée)</translation>
    </message>
</context>
<context>
    <name>vigil::gui::TextSize</name>
    <message>
        <source>&amp;Larger text</source>
        <translation>&amp;Agrandir le texte</translation>
    </message>
    <message>
        <source>S&amp;maller text</source>
        <translation>Ré&amp;duire le texte</translation>
    </message>
    <message>
        <source>Text at %1 % of the normal size</source>
        <translation>Texte à %1 % de la taille normale</translation>
    </message>
    <message>
        <source>Normal te&amp;xt size</source>
        <translation>Taille normale du te&amp;xte</translation>
    </message>
</context>
<context>
    <name>vigil::gui::UserAdminWindow</name>
    <message>
        <source>operator</source>
        <translation>opérateur</translation>
    </message>
    <message>
        <source>technician</source>
        <translation>technicien</translation>
    </message>
    <message>
        <source>supervisor</source>
        <translation>superviseur</translation>
    </message>
    <message>
        <source>admin</source>
        <translation>administrateur</translation>
    </message>
    <message>
        <source>Vigil — users</source>
        <translation>Vigil — utilisateurs</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Utilisateur</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Rôle</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Failed logins</source>
        <translation>Connexions échouées</translation>
    </message>
    <message>
        <source>Cameras</source>
        <translation>Caméras</translation>
    </message>
    <message>
        <source>Set &amp;role</source>
        <translation>Changer le &amp;rôle</translation>
    </message>
    <message>
        <source>Reset &amp;password</source>
        <translation>Réinitialiser le &amp;mot de passe</translation>
    </message>
    <message>
        <source>Selected user:</source>
        <translation>Utilisateur sélectionné&#xa0;:</translation>
    </message>
    <message>
        <source>Add a user</source>
        <translation>Ajouter un utilisateur</translation>
    </message>
    <message>
        <source>&amp;Add user</source>
        <translation>&amp;Ajouter l&apos;utilisateur</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Nom</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Mot de passe</translation>
    </message>
    <message>
        <source>Busy; try again in a moment</source>
        <translation>Occupé&#xa0;; réessayez dans un instant</translation>
    </message>
    <message>
        <source>User %1 added as %2</source>
        <translation>Utilisateur %1 ajouté en tant que %2</translation>
    </message>
    <message>
        <source>Select a user first</source>
        <translation>Sélectionnez d&apos;abord un utilisateur</translation>
    </message>
    <message>
        <source>%1 is now %2</source>
        <translation>%1 est maintenant %2</translation>
    </message>
    <message>
        <source>New password of %1 (shown once, tell it in person): %2</source>
        <translation>Nouveau mot de passe de %1 (affiché une seule fois, à communiquer en personne)&#xa0;: %2</translation>
    </message>
    <message>
        <source>locked</source>
        <translation>verrouillé</translation>
    </message>
    <message>
        <source>active</source>
        <translation>actif</translation>
    </message>
    <message>
        <source>all</source>
        <translation>tous</translation>
    </message>
</context>
<context>
    <name>vigil::gui::VpCheck</name>
    <message>
        <source>Take a still picture, detect the vanishing points, then drag two or more lines by hand along edges that run to one of them (rails, platform edge). Vigil compares the point where your lines meet with the nearest detection.</source>
        <translation>Prenez une image fixe, détectez les points de fuite, puis tracez à la main deux lignes ou plus le long d&apos;arêtes qui vont vers l&apos;un d&apos;eux (rails, bord du quai). Vigil compare le point où vos lignes se croisent avec la détection la plus proche.</translation>
    </message>
    <message>
        <source>Take &amp;picture</source>
        <translation>&amp;Prendre l&apos;image</translation>
    </message>
    <message>
        <source>&amp;Detect vanishing points</source>
        <translation>&amp;Détecter les points de fuite</translation>
    </message>
    <message>
        <source>C&amp;lear lines</source>
        <translation>E&amp;ffacer les lignes</translation>
    </message>
    <message>
        <source>&amp;Record check</source>
        <translation>&amp;Enregistrer la vérification</translation>
    </message>
    <message>
        <source>Append this check to the camera&apos;s commissioning log</source>
        <translation>Ajouter cette vérification au journal de mise en service de la caméra</translation>
    </message>
    <message>
        <source>No live frame yet</source>
        <translation>Pas encore d&apos;image en direct</translation>
    </message>
    <message>
        <source>The picture must be an 8-bit colour image</source>
        <translation>L&apos;image doit être une image couleur 8 bits</translation>
    </message>
    <message>
        <source>Detecting the vanishing points…</source>
        <translation>Détection des points de fuite…</translation>
    </message>
    <message>
        <source>Detection failed: %1</source>
        <translation>Échec de la détection&#xa0;: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n vanishing point(s) detected</source>
        <translation>
            <numerusform>%n point de fuite détecté</numerusform>
            <numerusform>%n points de fuite détectés</numerusform>
        </translation>
    </message>
    <message>
        <source> (focal length %1 px)</source>
        <translation> (focale %1&#xa0;px)</translation>
    </message>
    <message>
        <source>Not detected yet.</source>
        <translation>Pas encore détecté.</translation>
    </message>
    <message>
        <source>No picture yet.</source>
        <translation>Pas encore d&apos;image.</translation>
    </message>
    <message>
        <source>Lines drawn: %1 (at least 2 needed).</source>
        <translation>Lignes tracées&#xa0;: %1 (au moins 2 nécessaires).</translation>
    </message>
    <message>
        <source>Your lines give no vanishing point: %1</source>
        <translation>Vos lignes ne donnent aucun point de fuite&#xa0;: %1</translation>
    </message>
    <message>
        <source>Your lines are parallel in the picture (direction %1, %2).</source>
        <translation>Vos lignes sont parallèles dans l&apos;image (direction %1, %2).</translation>
    </message>
    <message>
        <source>Your lines meet at (%1, %2), within %3 px of every line.</source>
        <translation>Vos lignes se croisent en (%1, %2), à moins de %3&#xa0;px de chaque ligne.</translation>
    </message>
    <message>
        <source>Nearest detection: the %1 vanishing point, %2° away%3.</source>
        <translation>Détection la plus proche&#xa0;: le point de fuite %1, à %2°%3.</translation>
    </message>
    <message>
        <source> (%1 px)</source>
        <translation> (%1&#xa0;px)</translation>
    </message>
    <message>
        <source>No detection to compare with (no focal length or no vanishing point).</source>
        <translation>Aucune détection à comparer (pas de focale ou pas de point de fuite).</translation>
    </message>
    <message>
        <source>Nothing to record: draw at least two lines first</source>
        <translation>Rien à enregistrer&#xa0;: tracez d&apos;abord au moins deux lignes</translation>
    </message>
    <message>
        <source>The check was not recorded: %1</source>
        <translation>La vérification n&apos;a pas été enregistrée&#xa0;: %1</translation>
    </message>
    <message>
        <source>Recorded in %1.</source>
        <translation>Enregistré dans %1.</translation>
    </message>
    <message>
        <source>Still picture of the camera</source>
        <translation>Image fixe de la caméra</translation>
    </message>
    <message>
        <source>Pictures (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</source>
        <translation>Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)</translation>
    </message>
    <message>
        <source>&amp;Open picture…</source>
        <translation>&amp;Ouvrir une image…</translation>
    </message>
    <message>
        <source>A still from the camera&apos;s full-resolution stream (its snapshot): the vanishing points far outside the picture, and so the focal length, are found more precisely than on a live frame</source>
        <translation>Une image fixe du flux pleine résolution de la caméra (son instantané) : les points de fuite loin hors de l&apos;image, et donc la focale, sont trouvés plus précisément que sur une image en direct</translation>
    </message>
    <message>
        <source>Cannot read the picture %1</source>
        <translation>Impossible de lire l&apos;image %1</translation>
    </message>
    <message>
        <source>Secondary vanishing points (in italics) are not part of the Manhattan frame: stairs, escalators, walls turned about the vertical.</source>
        <translation>Les points de fuite secondaires (en italique) ne font pas partie du repère de Manhattan : escaliers, escalators, murs tournés autour de la verticale.</translation>
    </message>
    <message>
        <source>Enhancement cancelled; the picture is unchanged.</source>
        <translation>Amélioration annulée ; l’image n’a pas changé.</translation>
    </message>
    <message>
        <source>&amp;Cancel enhancement</source>
        <translation>A&amp;nnuler l’amélioration</translation>
    </message>
    <message>
        <source>&amp;Enhance from %1 frames</source>
        <translation>&amp;Améliorer à partir de %1 images</translation>
    </message>
    <message>
        <source>Enhanced picture from %1 live frames (%2×%3).</source>
        <translation>Image améliorée à partir de %1 images en direct (%2×%3).</translation>
    </message>
    <message>
        <source>%1; the picture is unchanged.</source>
        <translation>%1 ; l’image n’a pas changé.</translation>
    </message>
    <message>
        <source>Takes %1 live frames %2 s apart and fuses them into a sharper picture %3 pixels wide (640×480 frames give 1280×960), then detects the vanishing points on it</source>
        <translation>Prend %1 images en direct à %2 s d’intervalle et les fusionne en une image plus nette de %3 pixels de large (des images 640×480 donnent 1280×960), puis y détecte les points de fuite</translation>
    </message>
</context>
<context>
    <name>vigil::gui::ZoneEditor</name>
    <message>
        <source>Take a still picture of the empty scene, then outline each danger zone (click its corners) or cluster the colours and make a zone of the platform band&apos;s cluster. Zones are used by the live alarms once saved.</source>
        <translation>Prenez une image fixe de la scène vide, puis tracez chaque zone de danger (cliquez ses coins) ou groupez les couleurs et faites une zone du groupe de la bande du quai. Une fois enregistrées, les zones servent aux alarmes en direct.</translation>
    </message>
    <message>
        <source>Take &amp;picture</source>
        <translation>&amp;Prendre l&apos;image</translation>
    </message>
    <message>
        <source>Use the current live frame as the still picture (choose a moment when the zone is empty)</source>
        <translation>Utiliser l&apos;image en direct actuelle comme image fixe (choisissez un moment où la zone est vide)</translation>
    </message>
    <message>
        <source>&amp;Outline a zone</source>
        <translation>&amp;Tracer une zone</translation>
    </message>
    <message>
        <source>Click the zone&apos;s corners on the picture; Enter closes it, Backspace removes a corner, Esc abandons</source>
        <translation>Cliquez les coins de la zone sur l&apos;image&#xa0;; Entrée la ferme, Retour arrière retire un coin, Échap abandonne</translation>
    </message>
    <message>
        <source>&amp;Cluster colours</source>
        <translation>&amp;Grouper les couleurs</translation>
    </message>
    <message>
        <source>Fuzzy C-means on the picture&apos;s colours with the number of clusters chosen automatically</source>
        <translation>C-moyennes floues sur les couleurs de l&apos;image, nombre de groupes choisi automatiquement</translation>
    </message>
    <message>
        <source>Zone from &amp;selected cluster</source>
        <translation>Zone du groupe &amp;sélectionné</translation>
    </message>
    <message>
        <source>A zone of the pixels in the selected colour cluster, inside the selected outline if one is selected</source>
        <translation>Une zone des pixels du groupe de couleurs sélectionné, à l&apos;intérieur du contour sélectionné s&apos;il y en a un</translation>
    </message>
    <message>
        <source>&amp;Remove zone</source>
        <translation>&amp;Retirer la zone</translation>
    </message>
    <message>
        <source>Zones (double-click a name to rename it)</source>
        <translation>Zones (double-cliquez un nom pour le renommer)</translation>
    </message>
    <message>
        <source>Colour clusters of the picture</source>
        <translation>Groupes de couleurs de l&apos;image</translation>
    </message>
    <message>
        <source>Save zones</source>
        <translation>Enregistrer les zones</translation>
    </message>
    <message>
        <source>Write the zones file of this camera (Ctrl+S)</source>
        <translation>Écrire le fichier des zones de cette caméra (Ctrl+S)</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Revenir</translation>
    </message>
    <message>
        <source>Undo zone change</source>
        <translation>Annuler la modification de zone</translation>
    </message>
    <message>
        <source>Redo zone change</source>
        <translation>Rétablir la modification de zone</translation>
    </message>
    <message>
        <source>Remove zone</source>
        <translation>Retirer la zone</translation>
    </message>
    <message numerus="yes">
        <source>%n zone(s) loaded from %1</source>
        <translation>
            <numerusform>%n zone chargée depuis %1</numerusform>
            <numerusform>%n zones chargées depuis %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The zones file cannot be used (%1); starting with no zones</source>
        <translation>Le fichier des zones est inutilisable (%1)&#xa0;; démarrage sans zone</translation>
    </message>
    <message>
        <source>No zones yet for this camera</source>
        <translation>Pas encore de zone pour cette caméra</translation>
    </message>
    <message>
        <source>Not applied: %1</source>
        <translation>Non appliqué&#xa0;: %1</translation>
    </message>
    <message>
        <source>No live frame yet</source>
        <translation>Pas encore d&apos;image en direct</translation>
    </message>
    <message>
        <source>The picture must be an 8-bit colour image</source>
        <translation>L&apos;image doit être une image couleur 8 bits</translation>
    </message>
    <message>
        <source>Zones scaled to the picture&apos;s size</source>
        <translation>Zones mises à l&apos;échelle de l&apos;image</translation>
    </message>
    <message>
        <source>The zones were drawn on a picture of another shape (%1); remove them or use that camera&apos;s size</source>
        <translation>Les zones ont été tracées sur une image d&apos;une autre forme (%1)&#xa0;; retirez-les ou utilisez la taille de cette caméra</translation>
    </message>
    <message>
        <source>Still picture taken (%1 × %2)</source>
        <translation>Image fixe prise (%1 × %2)</translation>
    </message>
    <message>
        <source>Click the zone&apos;s first corner on the picture</source>
        <translation>Cliquez le premier coin de la zone sur l&apos;image</translation>
    </message>
    <message>
        <source>zone</source>
        <translation>zone</translation>
    </message>
    <message>
        <source>Zone &quot;%1&quot; outlined</source>
        <translation>Zone «&#xa0;%1&#xa0;» tracée</translation>
    </message>
    <message>
        <source>Clustering the picture&apos;s colours…</source>
        <translation>Groupement des couleurs de l&apos;image…</translation>
    </message>
    <message>
        <source>Clustering failed: %1</source>
        <translation>Échec du groupement&#xa0;: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n colour cluster(s) found; select the band&apos;s and press &quot;Zone from selected cluster&quot;</source>
        <translation>
            <numerusform>%n groupe de couleurs trouvé&#xa0;; sélectionnez celui de la bande et appuyez sur «&#xa0;Zone du groupe sélectionné&#xa0;»</numerusform>
            <numerusform>%n groupes de couleurs trouvés&#xa0;; sélectionnez celui de la bande et appuyez sur «&#xa0;Zone du groupe sélectionné&#xa0;»</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a colour cluster first</source>
        <translation>Sélectionnez d&apos;abord un groupe de couleurs</translation>
    </message>
    <message>
        <source>colour zone</source>
        <translation>zone de couleur</translation>
    </message>
    <message>
        <source>Zone &quot;%1&quot; from colour cluster %2</source>
        <translation>Zone «&#xa0;%1&#xa0;» du groupe de couleurs %2</translation>
    </message>
    <message>
        <source>Zone &quot;%1&quot; removed</source>
        <translation>Zone «&#xa0;%1&#xa0;» retirée</translation>
    </message>
    <message>
        <source>Zone &quot;%1&quot; renamed &quot;%2&quot;</source>
        <translation>Zone «&#xa0;%1&#xa0;» renommée «&#xa0;%2&#xa0;»</translation>
    </message>
    <message>
        <source>No camera to save zones for</source>
        <translation>Aucune caméra pour laquelle enregistrer les zones</translation>
    </message>
    <message>
        <source>Take a picture first: zones are drawn on the camera&apos;s picture size</source>
        <translation>Prenez d&apos;abord une image&#xa0;: les zones sont tracées à la taille de l&apos;image de la caméra</translation>
    </message>
    <message>
        <source>Not saved: %1</source>
        <translation>Non enregistré&#xa0;: %1</translation>
    </message>
    <message numerus="yes">
        <source>%n zone(s) saved to %1</source>
        <translation>
            <numerusform>%n zone enregistrée dans %1</numerusform>
            <numerusform>%n zones enregistrées dans %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Zones reverted to the saved file</source>
        <translation>Zones revenues au fichier enregistré</translation>
    </message>
    <message numerus="yes">
        <source>Outlined zone, %n corner(s)</source>
        <translation>
            <numerusform>Zone tracée, %n coin</numerusform>
            <numerusform>Zone tracée, %n coins</numerusform>
        </translation>
    </message>
    <message>
        <source>Colour cluster %1%2</source>
        <translation>Groupe de couleurs %1%2</translation>
    </message>
    <message>
        <source>, whole picture</source>
        <translation>, toute l&apos;image</translation>
    </message>
    <message>
        <source>, inside an outline</source>
        <translation>, à l&apos;intérieur d&apos;un contour</translation>
    </message>
    <message>
        <source>no camera</source>
        <translation>aucune caméra</translation>
    </message>
    <message>
        <source>Danger zones — %1 (not saved)</source>
        <translation>Zones de danger — %1 (non enregistrées)</translation>
    </message>
    <message>
        <source>Danger zones — %1</source>
        <translation>Zones de danger — %1</translation>
    </message>
    <message>
        <source>Cluster %1: %2 % of the picture (R %3, G %4, B %5)</source>
        <translation>Groupe %1&#xa0;: %2&#xa0;% de l&apos;image (R %3, V %4, B %5)</translation>
    </message>
    <message>
        <source>The zones file %1 does not exist yet: saving creates it</source>
        <translation>Le fichier de zones %1 n’existe pas encore&#xa0;: l’enregistrement le crée</translation>
    </message>
    <message>
        <source>The file that was there is kept as %1.</source>
        <translation>Le fichier qui s’y trouvait est conservé sous %1.</translation>
    </message>
    <message>
        <source>Not saved: the file %1 is in the way and cannot be set aside</source>
        <translation>Non enregistré&#xa0;: le fichier %1 occupe la place et ne peut pas être mis de côté</translation>
    </message>
</context>
<context>
    <name>vigil::gui::ZonesFile</name>
    <message numerus="yes">
        <source>%n zone(s) of the source itself</source>
        <translation>
            <numerusform>%n zone de la source elle-même</numerusform>
            <numerusform>%n zones de la source elle-même</numerusform>
        </translation>
    </message>
    <message>
        <source>no zones</source>
        <translation>aucune zone</translation>
    </message>
    <message>
        <source>The station names the zones file %1 for camera %2, but it does not exist: no danger zones are watched on it.</source>
        <translation>La station nomme le fichier de zones %1 pour la caméra %2, mais il n’existe pas&#xa0;: aucune zone de danger n’y est surveillée.</translation>
    </message>
    <message>
        <source>none: %1 is missing</source>
        <translation>aucune&#xa0;: %1 est absent</translation>
    </message>
    <message numerus="yes">
        <source>%n zone(s) from %1</source>
        <translation>
            <numerusform>%n zone de %1</numerusform>
            <numerusform>%n zones de %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The zones file %1 of camera %2 cannot be used (%3): no danger zones are watched on it; the file is left as it is.</source>
        <translation>Le fichier de zones %1 de la caméra %2 est inutilisable (%3)&#xa0;: aucune zone de danger n’y est surveillée&#xa0;; le fichier est laissé tel quel.</translation>
    </message>
    <message>
        <source>none: %1 cannot be used</source>
        <translation>aucune&#xa0;: %1 est inutilisable</translation>
    </message>
    <message>
        <source>The zones file %1 of camera %2 cannot be used (%3): the file is left as it is.</source>
        <translation>Le fichier de zones %1 de la caméra %2 est inutilisable (%3)&#xa0;: le fichier est laissé tel quel.</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::CameraHealthTable</name>
    <message>
        <source>offline since %1</source>
        <translation>hors ligne depuis %1</translation>
    </message>
    <message>
        <source>connecting…</source>
        <translation>connexion…</translation>
    </message>
    <message>
        <source>OK · %1 fps</source>
        <translation>OK · %1 i/s</translation>
    </message>
    <message>
        <source>Camera</source>
        <translation>Caméra</translation>
    </message>
    <message>
        <source>State</source>
        <translation>État</translation>
    </message>
    <message>
        <source>Frames/s</source>
        <translation>Images/s</translation>
    </message>
    <message>
        <source>Dropped</source>
        <translation>Perdues</translation>
    </message>
    <message>
        <source>Last frame</source>
        <translation>Dernière image</translation>
    </message>
    <message>
        <source>Reconnections</source>
        <translation>Reconnexions</translation>
    </message>
    <message>
        <source>Outages</source>
        <translation>Coupures</translation>
    </message>
    <message>
        <source>Camera health</source>
        <translation>État des caméras</translation>
    </message>
    <message>
        <source>online</source>
        <translation>en ligne</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>aucune pour l’instant</translation>
    </message>
    <message>
        <source>%1 s ago</source>
        <translation>il y a %1 s</translation>
    </message>
    <message>
        <source>%1 – %2</source>
        <translation>%1 – %2</translation>
    </message>
    <message>
        <source>%1 – still out</source>
        <translation>%1 – toujours coupée</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::CameraView</name>
    <message>
        <source>No signal</source>
        <translation>Pas de signal</translation>
    </message>
    <message>
        <source>Camera view</source>
        <translation>Vue caméra</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::CloudView3D</name>
    <message>
        <source>The 3D view needs an X display with OpenGL.</source>
        <translation>La vue 3D a besoin d&apos;un affichage X avec OpenGL.</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::ClusterOverlay</name>
    <message>
        <source>%1: %2 %</source>
        <translation>%1&#xa0;: %2&#xa0;%</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::DistanceChart</name>
    <message>
        <source>half-cylinder</source>
        <translation>demi-cylindre</translation>
    </message>
    <message>
        <source>prism</source>
        <translation>prisme</translation>
    </message>
    <message>
        <source>cuboid</source>
        <translation>pavé</translation>
    </message>
    <message>
        <source>Template distance d (lower fits better)</source>
        <translation>Distance d au modèle (plus faible = meilleur accord)</translation>
    </message>
    <message>
        <source>fitted shape</source>
        <translation>forme retenue</translation>
    </message>
    <message>
        <source>other templates</source>
        <translation>autres modèles</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::IncidentFilterBar</name>
    <message>
        <source>From</source>
        <translation>Du</translation>
    </message>
    <message>
        <source>To</source>
        <translation>Au</translation>
    </message>
    <message>
        <source>All cameras</source>
        <translation>Toutes les caméras</translation>
    </message>
    <message>
        <source>Any verdict</source>
        <translation>Tout verdict</translation>
    </message>
    <message>
        <source>Knife</source>
        <translation>Couteau</translation>
    </message>
    <message>
        <source>Umbrella</source>
        <translation>Parapluie</translation>
    </message>
    <message>
        <source>Uncertain</source>
        <translation>Incertain</translation>
    </message>
    <message>
        <source>Any review state</source>
        <translation>Tout état de revue</translation>
    </message>
    <message>
        <source>New</source>
        <translation>Nouveau</translation>
    </message>
    <message>
        <source>Reviewed</source>
        <translation>Revu</translation>
    </message>
    <message>
        <source>Escalated</source>
        <translation>Transmis</translation>
    </message>
    <message>
        <source>Tag</source>
        <translation>Étiquette</translation>
    </message>
    <message>
        <source>Clear filters</source>
        <translation>Effacer les filtres</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::IncidentView</name>
    <message>
        <source>Ambient (lights off)</source>
        <translation>Ambiant (éclairages éteints)</translation>
    </message>
    <message>
        <source>Light %1 on</source>
        <translation>Éclairage %1 allumé</translation>
    </message>
    <message>
        <source>new</source>
        <translation>nouveau</translation>
    </message>
    <message>
        <source>reviewed</source>
        <translation>revu</translation>
    </message>
    <message>
        <source>escalated</source>
        <translation>transmis</translation>
    </message>
    <message>
        <source>Mark &amp;reviewed</source>
        <translation>Marquer comme &amp;revu</translation>
    </message>
    <message>
        <source>&amp;Escalate</source>
        <translation>&amp;Transmettre</translation>
    </message>
    <message>
        <source>E&amp;xport evidence…</source>
        <translation>E&amp;xporter la preuve…</translation>
    </message>
    <message>
        <source>Add note</source>
        <translation>Ajouter une note</translation>
    </message>
    <message>
        <source>A note for the log (kept verbatim, signed with your name and the time)</source>
        <translation>Une note pour le journal (conservée telle quelle, signée de votre nom et de l&apos;heure)</translation>
    </message>
    <message>
        <source>Evidence</source>
        <translation>Preuves</translation>
    </message>
    <message>
        <source>Notes and tags</source>
        <translation>Notes et étiquettes</translation>
    </message>
    <message>
        <source>Hashes</source>
        <translation>Empreintes</translation>
    </message>
    <message>
        <source>Audit trail</source>
        <translation>Piste d&apos;audit</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Taille</translation>
    </message>
    <message>
        <source>SHA-256</source>
        <translation>SHA-256</translation>
    </message>
    <message>
        <source>#</source>
        <translation>N°</translation>
    </message>
    <message>
        <source>Time (UTC)</source>
        <translation>Heure (UTC)</translation>
    </message>
    <message>
        <source>User</source>
        <translation>Utilisateur</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Détail</translation>
    </message>
    <message>
        <source>Release &amp;hold</source>
        <translation>Lever la &amp;conservation</translation>
    </message>
    <message>
        <source>Evidence &amp;hold</source>
        <translation>&amp;Conservation de la preuve</translation>
    </message>
    <message>
        <source>No incident selected</source>
        <translation>Aucun incident sélectionné</translation>
    </message>
    <message>
        <source>Loading incident %1…</source>
        <translation>Chargement de l&apos;incident %1…</translation>
    </message>
    <message>
        <source>Incident %1 · %2</source>
        <translation>Incident %1 · %2</translation>
    </message>
    <message>
        <source>%1 UTC · raised by %2 · region %3×%4 at (%5, %6) · review: %7</source>
        <translation>%1 UTC · déclaré par %2 · région %3×%4 en (%5, %6) · revue&#xa0;: %7</translation>
    </message>
    <message>
        <source> · ON EVIDENCE HOLD</source>
        <translation> · PREUVE CONSERVÉE</translation>
    </message>
    <message>
        <source>No normal maps stored with this incident</source>
        <translation>Aucune carte de normales enregistrée avec cet incident</translation>
    </message>
    <message>
        <source>Stored maps %1 × %2 · %3 % valid</source>
        <translation>Cartes enregistrées %1 × %2 · %3&#xa0;% valides</translation>
    </message>
    <message>
        <source>Tags: %1</source>
        <translation>Étiquettes&#xa0;: %1</translation>
    </message>
    <message>
        <source>none</source>
        <translation>aucune</translation>
    </message>
    <message>
        <source>record</source>
        <translation>enregistrement</translation>
    </message>
    <message>
        <source>canonical row</source>
        <translation>ligne canonique</translation>
    </message>
    <message>
        <source>%1 × %2</source>
        <translation>%1 × %2</translation>
    </message>
    <message>
        <source>%1
sha256 %2
previous %3</source>
        <translation>%1
sha256 %2
précédent %3</translation>
    </message>
    <message>
        <source>The profile across the item is not kept in the incident log; the stored maps show the normals.</source>
        <translation>Le profil en travers de l&apos;objet n&apos;est pas conservé dans le journal des incidents ; les cartes enregistrées montrent les normales.</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::LightPanel</name>
    <message>
        <source>No lights connected</source>
        <translation>Aucun éclairage connecté</translation>
    </message>
    <message>
        <source>All off</source>
        <translation>Tout éteindre</translation>
    </message>
    <message>
        <source>Switch every light off</source>
        <translation>Éteindre tous les éclairages</translation>
    </message>
    <message>
        <source>Light %1 is on</source>
        <translation>L&apos;éclairage %1 est allumé</translation>
    </message>
    <message>
        <source>Light %1 is off</source>
        <translation>L&apos;éclairage %1 est éteint</translation>
    </message>
    <message>
        <source>Light %1: on</source>
        <translation>Éclairage %1&#xa0;: allumé</translation>
    </message>
    <message>
        <source>Light %1: off</source>
        <translation>Éclairage %1&#xa0;: éteint</translation>
    </message>
    <message>
        <source>Switch light %1 off</source>
        <translation>Éteindre l&apos;éclairage %1</translation>
    </message>
    <message>
        <source>Switch light %1 on</source>
        <translation>Allumer l&apos;éclairage %1</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::LineTool</name>
    <message>
        <source>Drag along an edge to draw a line</source>
        <translation>Faites glisser le long d&apos;une arête pour tracer une ligne</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::NormalMapView</name>
    <message>
        <source>No analysis yet: draw a region on the camera, then Illuminate &amp; analyse.</source>
        <translation>Pas encore d&apos;analyse&#xa0;: tracez une région sur l&apos;image de la caméra, puis Éclairer et analyser.</translation>
    </message>
    <message>
        <source>N_x (left – right)</source>
        <translation>N_x (gauche – droite)</translation>
    </message>
    <message>
        <source>−1 left</source>
        <translation>−1 gauche</translation>
    </message>
    <message>
        <source>+1 right</source>
        <translation>+1 droite</translation>
    </message>
    <message>
        <source>N_y (down – up)</source>
        <translation>N_y (bas – haut)</translation>
    </message>
    <message>
        <source>−1 down</source>
        <translation>−1 bas</translation>
    </message>
    <message>
        <source>+1 up</source>
        <translation>+1 haut</translation>
    </message>
    <message>
        <source>N_z (towards the camera)</source>
        <translation>N_z (vers la caméra)</translation>
    </message>
    <message>
        <source>0 grazing</source>
        <translation>0 rasant</translation>
    </message>
    <message>
        <source>1 facing</source>
        <translation>1 de face</translation>
    </message>
    <message>
        <source>Albedo</source>
        <translation>Albédo</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::PolygonTool</name>
    <message>
        <source>Click the next corner; Enter or a click on the first corner closes the zone, Backspace removes a corner, Esc abandons it</source>
        <translation>Cliquez le coin suivant&#xa0;; Entrée ou un clic sur le premier coin ferme la zone, Retour arrière retire un coin, Échap l&apos;abandonne</translation>
    </message>
    <message>
        <source>A zone needs at least 3 corners</source>
        <translation>Une zone demande au moins 3 coins</translation>
    </message>
    <message>
        <source>Zone abandoned</source>
        <translation>Zone abandonnée</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::ProfileChart</name>
    <message>
        <source>No profile yet.</source>
        <translation>Pas encore de profil.</translation>
    </message>
    <message>
        <source>measured</source>
        <translation>mesuré</translation>
    </message>
    <message>
        <source>N_x across the item</source>
        <translation>N_x en travers de l&apos;objet</translation>
    </message>
    <message>
        <source>N_z across the item</source>
        <translation>N_z en travers de l&apos;objet</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::RoiTool</name>
    <message>
        <source>Clear region</source>
        <translation>Effacer la région</translation>
    </message>
    <message>
        <source>Set region</source>
        <translation>Définir la région</translation>
    </message>
    <message>
        <source>Region cleared</source>
        <translation>Région effacée</translation>
    </message>
    <message>
        <source>Region %1 × %2 at (%3, %4)</source>
        <translation>Région %1 × %2 en (%3, %4)</translation>
    </message>
    <message>
        <source>Drag to draw a region first; a click then places one of the same size</source>
        <translation>Faites d&apos;abord glisser pour tracer une région&#xa0;; un clic en place ensuite une de même taille</translation>
    </message>
    <message>
        <source>Place region</source>
        <translation>Placer la région</translation>
    </message>
    <message>
        <source>Draw region</source>
        <translation>Tracer la région</translation>
    </message>
    <message>
        <source>Move region</source>
        <translation>Déplacer la région</translation>
    </message>
    <message>
        <source>Resize region</source>
        <translation>Redimensionner la région</translation>
    </message>
    <message>
        <source>Region change cancelled</source>
        <translation>Modification de la région annulée</translation>
    </message>
    <message>
        <source>Nudge region</source>
        <translation>Décaler la région</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::RulerTool</name>
    <message>
        <source>Now click the point straight above it</source>
        <translation>Cliquez maintenant le point juste au-dessus</translation>
    </message>
    <message>
        <source>Now click the other end on the floor</source>
        <translation>Cliquez maintenant l&apos;autre extrémité au sol</translation>
    </message>
    <message>
        <source>horizon</source>
        <translation>horizon</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::StationPanel</name>
    <message>
        <source>Camera:</source>
        <translation>Caméra&#xa0;:</translation>
    </message>
    <message>
        <source>Scene:</source>
        <translation>Scène&#xa0;:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Graine&#xa0;:</translation>
    </message>
    <message>
        <source>Picture:</source>
        <translation>Image&#xa0;:</translation>
    </message>
    <message>
        <source>Frame rate:</source>
        <translation>Cadence&#xa0;:</translation>
    </message>
    <message>
        <source>Lights:</source>
        <translation>Éclairages&#xa0;:</translation>
    </message>
    <message>
        <source>%1 × %2 px</source>
        <translation>%1 × %2 px</translation>
    </message>
    <message>
        <source>%1 fps (nominal)</source>
        <translation>%1 i/s (nominale)</translation>
    </message>
    <message>
        <source>Source:</source>
        <translation>Source :</translation>
    </message>
    <message>
        <source>Calibration:</source>
        <translation>Calibrage :</translation>
    </message>
    <message>
        <source>none: distant lights assumed</source>
        <translation>aucun : projecteurs supposés lointains</translation>
    </message>
    <message>
        <source>focal %1 px, camera %2 m above the floor</source>
        <translation>focale %1 px, caméra à %2 m du sol</translation>
    </message>
    <message>
        <source>focal %1 px, no metric scale</source>
        <translation>focale %1 px, sans échelle métrique</translation>
    </message>
    <message>
        <source>Zones:</source>
        <translation>Zones&#xa0;:</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::VerdictPanel</name>
    <message>
        <source>—</source>
        <translation>—</translation>
    </message>
    <message>
        <source>No verdict yet.</source>
        <translation>Pas encore de verdict.</translation>
    </message>
    <message>
        <source>No verdict</source>
        <translation>Pas de verdict</translation>
    </message>
    <message>
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <source>Analysing…</source>
        <translation>Analyse en cours…</translation>
    </message>
    <message>
        <source>Confidence: %1 %</source>
        <translation>Confiance&#xa0;: %1&#xa0;%</translation>
    </message>
    <message>
        <source>Object class not available: %1</source>
        <translation>Classe d&apos;objet indisponible : %1</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::VerdictWording</name>
    <message>
        <source>KNIFE</source>
        <translation>COUTEAU</translation>
    </message>
    <message>
        <source>UMBRELLA</source>
        <translation>PARAPLUIE</translation>
    </message>
    <message>
        <source>UNCERTAIN</source>
        <translation>INCERTAIN</translation>
    </message>
    <message>
        <source>%1 fits best (d %2, curvature %3)</source>
        <translation>%1 convient le mieux (d %2, courbure %3)</translation>
    </message>
    <message>
        <source>only %1 % of the item&apos;s pixels are valid: item in shadow, saturated or too dark</source>
        <translation>seulement %1 % des pixels de l&apos;objet sont valides : objet dans l&apos;ombre, saturé ou trop sombre</translation>
    </message>
    <message>
        <source>item axis lies along the light baseline (%1 degrees from vertical): curvature not observable with these two lights</source>
        <translation>l&apos;axe de l&apos;objet suit la ligne des éclairages (%1 degrés de la verticale) : courbure non observable avec ces deux éclairages</translation>
    </message>
    <message>
        <source>no template fits the item (nearest: %1, d %2, curvature %3): the item was not found inside the rectangle, or it is another shape</source>
        <translation>aucun modèle ne correspond à l&apos;objet (le plus proche : %1, d %2, courbure %3) : l&apos;objet n&apos;a pas été trouvé dans le rectangle, ou c&apos;est une autre forme</translation>
    </message>
    <message>
        <source>%1: faceted, neither a flat blade nor a rounded canopy</source>
        <translation>%1 : à facettes, ni une lame plate ni une toile arrondie</translation>
    </message>
    <message>
        <source>%1, but the templates are too close to tell (confidence %2)</source>
        <translation>%1, mais les modèles sont trop proches pour trancher (confiance %2)</translation>
    </message>
    <message>
        <source>%1: flat like a blade</source>
        <translation>%1 : plat comme une lame</translation>
    </message>
    <message>
        <source>%1: rounded like a folded umbrella</source>
        <translation>%1 : arrondi comme un parapluie replié</translation>
    </message>
    <message>
        <source>bench</source>
        <translation>banc</translation>
    </message>
    <message>
        <source>shelter</source>
        <translation>abri</translation>
    </message>
    <message>
        <source>dustbin</source>
        <translation>poubelle</translation>
    </message>
    <message>
        <source>knife</source>
        <translation>couteau</translation>
    </message>
    <message>
        <source>umbrella</source>
        <translation>parapluie</translation>
    </message>
    <message>
        <source>Object: %1 (%2 %) · %3</source>
        <translation>Objet : %1 (%2 %) · %3</translation>
    </message>
    <message>
        <source>Alert if: %1</source>
        <translation>Alerter si : %1</translation>
    </message>
    <message>
        <source>Object: not classified (the item&apos;s shape was not measured)</source>
        <translation>Objet : non classé (la forme de l&apos;objet n&apos;a pas été mesurée)</translation>
    </message>
    <message>
        <source>the item looks flat only once tilted by %1 degrees (cuboid d %2, facing the camera %3): a tilted blade cannot be told from a curve the lights do not see</source>
        <translation>l&apos;objet ne paraît plat qu&apos;incliné de %1 degrés (pavé d %2, face à la caméra %3) : une lame inclinée ne se distingue pas d&apos;une courbure que les éclairages ne voient pas</translation>
    </message>
    <message>
        <source>Distance from the floor under the holder&apos;s feet (calibrated camera)</source>
        <translation>Distance donnée par le sol sous les pieds du porteur (caméra calibrée)</translation>
    </message>
    <message>
        <source>Distance from the lights&apos; aim set at commissioning (calibrated camera)</source>
        <translation>Distance donnée par la visée des projecteurs réglée à la mise en service (caméra calibrée)</translation>
    </message>
    <message>
        <source>Distance from depth</source>
        <translation>Distance donnée par la profondeur</translation>
    </message>
    <message>
        <source>Uncalibrated: distant lights assumed (commission this camera)</source>
        <translation>Non calibrée : projecteurs supposés lointains (mettez cette caméra en service)</translation>
    </message>
    <message>
        <source>the depth sensor gave no frame (unplugged or stopped?)</source>
        <translation>le capteur de profondeur n&apos;a donné aucune image (débranché ou arrêté ?)</translation>
    </message>
    <message>
        <source>the depth frame is not a 16-bit depth image of the expected size</source>
        <translation>l&apos;image de profondeur n&apos;est pas une image 16 bits de la taille attendue</translation>
    </message>
    <message>
        <source>the depth sensor&apos;s intrinsics or pose are missing or absurd</source>
        <translation>les paramètres intrinsèques ou la pose du capteur de profondeur manquent ou sont absurdes</translation>
    </message>
    <message>
        <source>no valid depth on the region</source>
        <translation>aucune profondeur valide sur la région</translation>
    </message>
    <message>
        <source>the camera is not calibrated, so the depth cannot be registered to it</source>
        <translation>la caméra n&apos;est pas calibrée : la profondeur ne peut pas y être recalée</translation>
    </message>
    <message>
        <source>Distance from depth: %1 m</source>
        <translation>Distance donnée par la profondeur : %1 m</translation>
    </message>
    <message>
        <source>Depth not used: %1</source>
        <translation>Profondeur non utilisée : %1</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::VpOverlay</name>
    <message>
        <source>horizon</source>
        <translation>horizon</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::VpTable</name>
    <message>
        <source>#</source>
        <translation>N°</translation>
    </message>
    <message>
        <source>Vanishing point</source>
        <translation>Point de fuite</translation>
    </message>
    <message>
        <source>Where</source>
        <translation>Position</translation>
    </message>
    <message>
        <source>Support</source>
        <translation>Lignes</translation>
    </message>
</context>
<context>
    <name>vigil::widgets::ZoneAlarmList</name>
    <message>
        <source>%1  %2: person %3 entered</source>
        <translation>%1  %2&#xa0;: la personne %3 est entrée</translation>
    </message>
    <message>
        <source>%1  %2: person %3 left</source>
        <translation>%1  %2&#xa0;: la personne %3 est sortie</translation>
    </message>
    <message>
        <source>No danger zone on this camera</source>
        <translation>Aucune zone de danger sur cette caméra</translation>
    </message>
    <message>
        <source>Zone watch: learning the empty scene…</source>
        <translation>Surveillance des zones&#xa0;: apprentissage de la scène vide…</translation>
    </message>
    <message>
        <source>Zones clear</source>
        <translation>Zones libres</translation>
    </message>
    <message>
        <source>ALARM: someone in %1</source>
        <translation>ALARME&#xa0;: quelqu&apos;un dans %1</translation>
    </message>
</context>
</TS>
