<!-- The walk-through of doc/walkthrough.md: one textured, lit triangle,
     tilted away from the camera so that its texture shrinks with distance. -->
<world>
    <window width="96" height="64" />
    <camera>
        <position x="0" y="0.4" z="2.6" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="1" far="20" />
    </camera>
    <lights>
        <light type="point" posx="1" posy="2" posz="3" />
    </lights>
    <group>
        <transform> <rotate angle="-62" x="1" y="0" z="0" /> </transform>
        <models>
            <model file="walkthrough/triangle.3d">
                <texture file="../textures/checker.png" />
                <color> <diffuse R="230" G="220" B="200" /> <ambient R="40" G="40" B="40" />
                        <specular R="120" G="120" B="120" /> <shininess value="20" /> </color>
            </model>
        </models>
    </group>
</world>
