<mujoco/> the user's own
