<!-- The EASY4-like robot on flat ground, for viewing: python -m mujoco.viewer --mjcf robots/scene.xml
     The locomotion environment composes the same model from RobotScene (easy4.xml) and
     GroundScene (ground.xml). -->
<mujoco model="easy4 scene">
  <include file="easy4.xml"/>
  <include file="ground.xml"/>
</mujoco>
