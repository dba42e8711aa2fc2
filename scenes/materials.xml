<!-- Materials: the same sphere five times under one directional light:
     matte, a broad highlight, a tight highlight, emissive, and a strong
     ambient colour (the light model's ambient is white, as in the
     assignment's phase-4 notes, so a material's ambient shows as given). -->
<world>
    <window width="640" height="240" />
    <camera>
        <position x="0" y="1" z="9" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="40" near="1" far="50" />
    </camera>
    <lights>
        <light type="directional" dirx="-0.5" diry="0.6" dirz="1" />
    </lights>
    <group>
        <group>
            <transform> <translate x="-4" y="0" z="0" /> </transform>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="200" G="60" B="50" /> <ambient R="20" G="6" B="5" /> </color> </model> </models>
        </group>
        <group>
            <transform> <translate x="-2" y="0" z="0" /> </transform>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="200" G="60" B="50" /> <ambient R="20" G="6" B="5" /> <specular R="200" G="200" B="200" /> <shininess value="8" /> </color> </model> </models>
        </group>
        <group>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="200" G="60" B="50" /> <ambient R="20" G="6" B="5" /> <specular R="255" G="255" B="255" /> <shininess value="100" /> </color> </model> </models>
        </group>
        <group>
            <transform> <translate x="2" y="0" z="0" /> </transform>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="60" G="60" B="60" /> <ambient R="0" G="0" B="0" /> <emissive R="120" G="180" B="40" /> </color> </model> </models>
        </group>
        <group>
            <transform> <translate x="4" y="0" z="0" /> </transform>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="60" G="60" B="200" /> <ambient R="90" G="40" B="0" /> </color> </model> </models>
        </group>
    </group>
</world>
