<mujoco model="malformed">
  <worldbody>
    <body name="a">
      <geom type="sphere" size="0.1"/>
  </worldbody>
</mujoco>
