<mujoco>
  <asset>
    <mesh name="zero" file="/dev/zero"/>
  </asset>
</mujoco>
