<!-- The classic-mistakes gallery of doc/mistakes.md (render-frame - -mistake):
     a textured floor going into the distance (perspective and mipmaps), the
     Earth on a sphere (which way up the texture is), a squashed shiny
     sphere (how normals are transformed), and a box drawn before the
     sphere it stands in front of (the depth test). -->
<world>
    <window width="320" height="200" />
    <camera>
        <position x="0" y="2.2" z="6" />
        <lookAt x="0" y="0.6" z="0" />
        <projection fov="50" near="1" far="60" />
    </camera>
    <lights>
        <light type="point" posx="3" posy="5" posz="4" />
    </lights>
    <group>
        <transform> <scale x="6" y="1" z="8" /> </transform>
        <models>
            <model file="mistakes/floor.3d">
                <texture file="../textures/checker.png" />
                <color> <diffuse R="230" G="230" B="230" /> <ambient R="60" G="60" B="60" /> </color>
            </model>
        </models>
    </group>
    <group>
        <transform> <translate x="1.3" y="1.2" z="-1.5" /> </transform>
        <models>
            <model file="models/box.3d">
                <color> <diffuse R="200" G="80" B="60" /> <ambient R="40" G="20" B="20" /> </color>
            </model>
        </models>
    </group>
    <group>
        <transform> <translate x="1.6" y="1.0" z="-3.5" /> <scale x="0.9" y="0.9" z="0.9" /> </transform>
        <models>
            <model file="models/sphere.3d">
                <color> <diffuse R="90" G="140" B="220" /> <ambient R="20" G="30" B="50" /> </color>
            </model>
        </models>
    </group>
    <group>
        <transform> <translate x="-1.4" y="1.0" z="0" /> <rotate angle="-20" x="0" y="1" z="0" /> <scale x="0.9" y="0.9" z="0.9" /> </transform>
        <models>
            <model file="models/sphere.3d">
                <texture file="../textures/earth.png" />
                <color> <diffuse R="255" G="255" B="255" /> <ambient R="60" G="60" B="60" /> </color>
            </model>
        </models>
    </group>
    <group>
        <transform> <translate x="0.2" y="0.7" z="1.6" /> <scale x="1.2" y="0.4" z="0.6" /> </transform>
        <models>
            <model file="models/sphere.3d">
                <color> <diffuse R="220" G="200" B="60" /> <ambient R="40" G="40" B="10" />
                        <specular R="255" G="255" B="255" /> <shininess value="30" /> </color>
            </model>
        </models>
    </group>
</world>
