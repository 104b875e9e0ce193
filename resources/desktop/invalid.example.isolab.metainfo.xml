<?xml version="1.0" encoding="UTF-8"?>
<!-- The id follows the project's homepage (example.invalid) in reverse-DNS order. -->
<component type="desktop-application">
  <id>invalid.example.isolab</id>
  <metadata_license>MIT</metadata_license>
  <project_license>MIT</project_license>
  <name>Isolab</name>
  <summary>Design low-frequency vibration isolators</summary>
  <developer_name>Isolab developers</developer_name>
  <description>
    <p>
      Isolab is a design workbench for passive vibration isolators with a very low natural
      frequency, built on the potential method: add an unstable system (inverted pendulum,
      oblique springs, magnets, buckled beams) to a stable one until the total potential is
      nearly flat, and watch stability, natural frequency and transmissibility change as you
      drag.
    </p>
    <ul>
      <li>Original, added and total potentials with drag handles on the added system</li>
      <li>Equilibria and stability, linear and amplitude-dependent natural frequency</li>
      <li>Transmissibility: linear, time-domain and harmonic balance</li>
      <li>Parameter sweeps, load sensitivity and vector PDF reports</li>
      <li>A headless command line for scripts</li>
    </ul>
  </description>
  <launchable type="desktop-id">isolab.desktop</launchable>
  <icon type="stock">isolab</icon>
  <url type="homepage">https://example.invalid/isolab</url>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>vibration</keyword>
    <keyword>isolator</keyword>
    <keyword>quasi-zero stiffness</keyword>
    <keyword>natural frequency</keyword>
    <keyword>transmissibility</keyword>
  </keywords>
  <provides>
    <binary>isolab</binary>
    <mediatype>application/x-isolab</mediatype>
  </provides>
  <releases>
    <release version="0.1.0" date="2026-12-14">
      <description>
        <p>First release.</p>
      </description>
    </release>
  </releases>
  <content_rating type="oars-1.1"/>
</component>
