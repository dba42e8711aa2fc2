<!-- Textures: mipmapped, filtered, modulated by the lighting. Grass on a
     floor running to the horizon (minification and the level of detail per
     2x2 quad), wood on a box, a checker on a cone and a torus, and the
     procedural Earth on a sphere. -->
<world>
    <window width="640" height="400" />
    <camera>
        <position x="0" y="2.2" z="5.5" />
        <lookAt x="0" y="0.4" z="0" />
        <projection fov="55" near="0.5" far="80" />
    </camera>
    <lights>
        <light type="point" posx="3" posy="4" posz="3" />
    </lights>
    <group>
        <group>
            <transform> <scale x="4" y="1" z="4" /> </transform>
            <models> <model file="models/plane.3d"> <texture file="../textures/grass.png" /> </model> </models>
        </group>
        <group>
            <transform> <translate x="-1.6" y="0.5" z="0" /> <rotate angle="30" x="0" y="1" z="0" /> </transform>
            <models> <model file="models/box.3d"> <texture file="../textures/wood.png" /> </model> </models>
        </group>
        <group>
            <transform> <translate x="0" y="0" z="-0.5" /> </transform>
            <models> <model file="models/cone.3d"> <texture file="../textures/checker.png" /> </model> </models>
        </group>
        <group>
            <transform> <translate x="1.6" y="0.7" z="0" /> <rotate angle="-60" x="0" y="1" z="0" /> <scale x="0.7" y="0.7" z="0.7" /> </transform>
            <models> <model file="models/sphere.3d"> <texture file="../textures/earth.png" /> </model> </models>
        </group>
        <group>
            <transform> <translate x="0.2" y="0.25" z="1.4" /> <rotate angle="20" x="1" y="0" z="0" /> <scale x="0.6" y="0.6" z="0.6" /> </transform>
            <models> <model file="models/torus.3d"> <texture file="../textures/checker.png" /> </model> </models>
        </group>
    </group>
</world>
