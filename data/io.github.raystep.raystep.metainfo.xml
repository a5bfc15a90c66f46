<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata: what software centres show about raystep. -->
<component type="desktop-application">
  <id>io.github.raystep.raystep</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>raystep</name>
  <summary>Step through the ray-casting lecture one ray at a time</summary>
  <developer_name>The raystep authors</developer_name>
  <summary xml:lang="pt-BR">A aula de traçado de raios passo a passo, um raio por vez</summary>
  <description>
    <p>
      raystep runs the ray-casting lecture (observer Po, target Pa, the view
      vector VV, the displacements DXTF and DYTF, the scan loop) as a
      step-by-step debugger: one panel builds the picture pixel by pixel,
      another draws the lecture's figure in 3D with the current ray, and the
      loop and the intersection equations are shown with live numbers.
    </p>
    <p>
      It can also run the lecture exactly as printed, slips included, one
      switch per slip, so students see why each fix matters.
    </p>
  </description>
  <launchable type="desktop-id">io.github.raystep.raystep.desktop</launchable>
  <provides>
    <binary>raystep</binary>
  </provides>
  <categories>
    <category>Education</category>
    <category>Science</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-16"/>
  </releases>
</component>
