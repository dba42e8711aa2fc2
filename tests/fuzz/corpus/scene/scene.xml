<scene>
  <lights> <light type="POINT" posX="0" posY="5" posZ="0" diffR="0.5" /> </lights>
  <model file="m.3d" />
  <group nome="x"> <translate X="1" Z="2" /> <rotate angle="90" axisZ="1" /> <scale Y="3" /> <color R="0.5" G="1" B="0" />
    <models> <model file="m.3d" texture="t.png" diffR="1" ambiR="0.5" emisB="1" shine="10" /> </models>
    <group> <translate time="3"> <point X="0" Y="0" Z="0" /> <point X="1" Y="0" Z="0" /> <point X="1" Y="0" Z="1" /> <point X="0" Y="1" Z="1" /> </translate> <models> <model file="m.3d" /> </models> </group>
  </group>
</scene>
