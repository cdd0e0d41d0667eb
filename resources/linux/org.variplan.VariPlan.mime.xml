<?xml version="1.0" encoding="UTF-8"?>
<!-- A VariPlan project is JSON whose first bytes hold "format": "variplan-project": the magic makes
     such a .json open in VariPlan while other JSON files keep their own application. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-variplan-project">
    <comment>VariPlan project</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.variplan"/>
    <magic priority="80">
      <match type="string" value="variplan-project" offset="0:256"/>
    </magic>
    <icon name="org.variplan.VariPlan"/>
  </mime-type>
</mime-info>
