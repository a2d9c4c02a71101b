<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.catenarystudio.CatenaryStudio</id>
  <metadata_license>FSFAP</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>

  <name>Catenary Studio</name>
  <summary>Design and dynamic simulation of railway overhead contact lines</summary>
  <developer_name>Catenary Studio maintainers</developer_name>

  <description>
    <p>
      Catenary Studio designs railway overhead contact lines (catenaries) and simulates their
      interaction with train pantographs.
    </p>
    <ul>
      <li>Static shape of the line: large-displacement cable statics with dropper form-finding</li>
      <li>Pantographs running through the line at speed, with contact, dropper slackening and
        aerodynamic lift</li>
      <li>Contact-force statistics, filtering and spectra, assessed against EN 50318 reference ranges</li>
      <li>Charts and an animated 3D view of the line and the pantographs</li>
      <li>A command-line tool, catenary-cli, for batch runs of the same JSON model files</li>
    </ul>
  </description>

  <launchable type="desktop-id">catenary-studio.desktop</launchable>
  <provides>
    <binary>catenary-studio</binary>
    <binary>catenary-cli</binary>
  </provides>

  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>catenary</keyword>
    <keyword>railway</keyword>
    <keyword>pantograph</keyword>
    <keyword>overhead line</keyword>
    <keyword>finite element</keyword>
  </keywords>

  <requires>
    <display_length compare="ge">768</display_length>
  </requires>
  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>

  <content_rating type="oars-1.1"/>

  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: statics with form-finding, pantograph dynamics, contact-force assessment,
          the desktop application and the command-line tool.</p>
      </description>
    </release>
  </releases>
</component>
