<!-- Lights: one of each type on a finely divided floor (per-vertex lighting
     needs vertices to show a spot's pool). A warm point light, a dim cool
     directional light, and a spot on the middle sphere. -->
<world>
    <window width="640" height="400" />
    <camera>
        <position x="0" y="4.5" z="7" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="55" near="1" far="50" />
    </camera>
    <lights>
        <light type="point" posx="-2.5" posy="1.5" posz="1.5" />
        <light type="directional" dirx="1" diry="0.8" dirz="0.3" intensity="0.35" />
        <light type="spot" posx="0" posy="4" posz="0" dirx="0" diry="-1" dirz="0" cutoff="25" exponent="4" />
    </lights>
    <group>
        <models>
            <model file="models/plane.3d">
                <color> <diffuse R="200" G="200" B="200" /> <ambient R="20" G="20" B="25" /> </color>
            </model>
        </models>
        <group>
            <transform> <translate x="-2" y="0.6" z="0" /> <scale x="0.6" y="0.6" z="0.6" /> </transform>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="230" G="120" B="60" /> <ambient R="10" G="5" B="5" /> </color> </model> </models>
        </group>
        <group>
            <transform> <translate x="0" y="0.6" z="0" /> <scale x="0.6" y="0.6" z="0.6" /> </transform>
            <models> <model file="models/sphere.3d"> <color> <diffuse R="220" G="220" B="220" /> <ambient R="10" G="10" B="10" /> <specular R="255" G="255" B="255" /> <shininess value="40" /> </color> </model> </models>
        </group>
        <group>
            <transform> <translate x="2" y="0" z="0" /> </transform>
            <models> <model file="models/cone.3d"> <color> <diffuse R="80" G="150" B="230" /> <ambient R="5" G="5" B="10" /> </color> </model> </models>
        </group>
    </group>
</world>
