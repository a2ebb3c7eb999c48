<mujoco>
  <option timestep="0.01"/>
</mujoco>
