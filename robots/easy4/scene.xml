<!-- The EASY4-like robot on flat ground, for viewing: python -m mujoco.viewer --mjcf robots/easy4/scene.xml
     The locomotion environment composes the same model from RobotScene (easy4/easy4.xml) and
     GroundScene (easy4/ground.xml). -->
<mujoco model="easy4 scene">
  <include file="easy4.xml"/>
  <include file="ground.xml"/>
</mujoco>
