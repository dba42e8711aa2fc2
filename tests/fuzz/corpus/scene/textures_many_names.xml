<world>
  <group>
    <models>
      <model file="m.3d"><texture file="t.png"/></model>
      <model file="./m.3d"><texture file="./t.png"/></model>
      <model file=".//m.3d"><texture file="link.png"/></model>
      <model file="m.3d"><texture file="u.tga"/></model>
      <model file="m.3d"><texture file="short.tga"/></model>
    </models>
  </group>
</world>
