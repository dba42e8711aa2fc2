<world>
  <window width="32" height="24" />
  <camera> <position x="6" y="2" z="4" /> <lookAt x="0" y="5" z="0" /> <up x="0" y="1" z="0" /> <projection fov="60" near="1" far="100" /> </camera>
  <lights> <light type="point" posx="2" posy="3" posz="1" /> <light type="directional" dirx="0" diry="1" dirz="0" /> <light type="spot" posx="0" posy="3" posz="0" dirx="0" diry="-1" dirz="0" cutoff="30" /> </lights>
  <group name="a">
    <transform> <translate x="1" y="0" z="0" /> <rotate angle="30" x="0" y="1" z="0" /> <scale x="0.4" y="0.5" z="0.5" /> </transform>
    <models> <model file="m.3d"> <texture file="t.png" /> <color> <diffuse R="100" G="100" B="50" /> <specular R="255" G="245" B="255" /> <shininess value="20" /> </color> </model> </models>
    <group> <transform> <translate time="4" align="true"> <point y="-1e30"0" z="1" /> <point x="0" y="3" z="0" /> <point x="0" y="0" z="-1" /> <point x="-1" y="1" z="0" /> </tran“ž‹šÁßÇrotate time="2" x="0" y="1" z="0" /> </transform>
      <models> <model file="m.3d" /> </models> </group>
  </group>
</world>
