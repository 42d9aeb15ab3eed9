<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="fr" sourcelanguage="en">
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
</context>
<context>
    <name>vigil::gui::CaptureWorker</name>
    <message>
        <source>the camera is not running</source>
        <translation>la caméra ne fonctionne pas</translation>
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
        <source>Simulated scene: station, board, knife or umbrella (default: station).</source>
        <translation>Scène simulée&#xa0;: station, board, knife ou umbrella (par défaut&#xa0;: station).</translation>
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
        <source>unknown scene &apos;%1&apos;: use station, board, knife or umbrella</source>
        <translation>scène inconnue «&#xa0;%1&#xa0;»&#xa0;: utilisez station, board, knife ou umbrella</translation>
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
        <translation>&amp;Analyse</translation>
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
        <source>&amp;Illuminate &amp;&amp; analyse</source>
        <translation>É&amp;clairer et analyser</translation>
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
        <source>Operator</source>
        <translation>Opérateur</translation>
    </message>
    <message>
        <source>Normal maps</source>
        <translation>Cartes des normales</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <source>&amp;Normal maps panel</source>
        <translation>Panneau &amp;Cartes des normales</translation>
    </message>
    <message>
        <source>&amp;Verdict panel</source>
        <translation>Panneau &amp;Verdict</translation>
    </message>
    <message>
        <source>Draw a region on the camera first</source>
        <translation>Tracez d&apos;abord une région sur l&apos;image de la caméra</translation>
    </message>
    <message>
        <source>Region %1 × %2 at (%3, %4) · %5 % valid · capture %6 ms, normals %7 ms</source>
        <translation>Région %1 × %2 en (%3, %4) · %5&#xa0;% valide · acquisition %6&#xa0;ms, normales %7&#xa0;ms</translation>
    </message>
    <message>
        <source>Analysis done: %1 % of the region measured</source>
        <translation>Analyse terminée&#xa0;: %1&#xa0;% de la région mesurée</translation>
    </message>
    <message>
        <source>The simulated scene holds no item to analyse</source>
        <translation>La scène simulée ne contient aucun objet à analyser</translation>
    </message>
    <message>
        <source>Illuminate &amp;&amp; analyse (Ctrl+I, or Space on the camera picture): cycle the lights and compute the normals in the region</source>
        <translation>Éclairer et analyser (Ctrl+I, ou Espace sur l&apos;image de la caméra)&#xa0;: allumer les éclairages tour à tour et calculer les normales dans la région</translation>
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
        <source>Classification not available in this build: only the normal maps are shown.</source>
        <translation>Classification non disponible dans cette version&#xa0;: seules les cartes des normales sont affichées.</translation>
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
        <source>Confidence: %1 %</source>
        <translation>Confiance&#xa0;: %1&#xa0;%</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <source>Template distances: %1</source>
        <translation>Distances aux modèles&#xa0;: %1</translation>
    </message>
</context>
</TS>
