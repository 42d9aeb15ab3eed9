<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright the Vigil developers -->
<component type="desktop-application">
  <id>org.vigilproject.Vigil</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Vigil</name>
  <summary>CCTV operator workstation that tells a knife from an umbrella</summary>
  <summary xml:lang="fr">Poste d'opérateur de vidéosurveillance qui distingue un couteau d'un parapluie</summary>
  <description>
    <p>
      Vigil is the operator's workstation of a CCTV control room. The operator draws a
      rectangle around a suspicious item; two lights beside the camera flash in turn, and
      Vigil recovers the item's surface normals (two-light photometric stereo) and says
      whether it is a flat blade, a rounded folded umbrella, or uncertain.
    </p>
    <ul>
      <li>Live video with the lights' states, surface normal maps and the verdict with its reasons</li>
      <li>Vanishing points for camera calibration and fuzzy C-means colour clusters for danger zones</li>
      <li>Danger zone alarms on the live stream</li>
      <li>A tamper-evident incident log with review, evidence hold, signed export and retention</li>
      <li>USB relay boards for the lights, and a built-in simulated station for training</li>
      <li>vigil-cli: every analysis as a headless command with JSON output</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.vigilproject.Vigil.desktop</launchable>
  <developer_name>The Vigil developers</developer_name>
  <provides>
    <binary>vigil</binary>
    <binary>vigil-cli</binary>
  </provides>
  <categories>
    <category>AudioVideo</category>
    <category>Video</category>
  </categories>
  <keywords>
    <keyword>CCTV</keyword>
    <keyword>surveillance</keyword>
    <keyword>incident</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-19">
      <description>
        <p>The first packaged release: the Debian package, desktop integration and a guide per role.</p>
      </description>
    </release>
  </releases>
</component>
