<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-isolab">
    <comment>Isolab design</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="isolab"/>
    <glob pattern="*.isolab"/>
    <!-- a project file is JSON whose "format" key is "isolab" (SPEC.md, section 2) -->
    <magic priority="60">
      <match type="string" value="&quot;format&quot;: &quot;isolab&quot;" offset="0:256"/>
      <match type="string" value="&quot;format&quot;:&quot;isolab&quot;" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
