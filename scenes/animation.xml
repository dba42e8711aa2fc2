<!-- Animation: a teapot on a closed Catmull-Rom loop through six points,
     aligned with the curve (its path drawn, draw="true"), and a box spinning
     about a tilted axis once every 4 seconds. A frame is a pure function of
     its time: the frame at t = 2.5 s is the same image whether it is
     rendered alone or as frame 62 of a sequence at 25 frames a second. -->
<world>
    <window width="480" height="360" />
    <camera>
        <position x="0" y="6" z="9" />
        <lookAt x="0" y="0" z="0" />
        <projection fov="50" near="1" far="60" />
    </camera>
    <lights>
        <light type="directional" dirx="0.4" diry="1" dirz="0.6" />
    </lights>
    <group>
        <group>
            <transform>
                <translate time="8" align="true" draw="true">
                    <point x="4" y="0" z="0" />
                    <point x="2" y="1.5" z="3" />
                    <point x="-2" y="0.5" z="3" />
                    <point x="-4" y="0" z="0" />
                    <point x="-2" y="-0.5" z="-3" />
                    <point x="2" y="-1" z="-3" />
                </translate>
                <rotate angle="-90" x="1" y="0" z="0" />
                <scale x="0.35" y="0.35" z="0.35" />
            </transform>
            <models> <model file="models/teapot.3d"> <color> <diffuse R="230" G="190" B="90" /> <specular R="255" G="255" B="255" /> <shininess value="50" /> </color> </model> </models>
        </group>
        <group>
            <transform> <rotate time="4" x="0.3" y="1" z="0.2" /> </transform>
            <models> <model file="models/box.3d"> <texture file="../textures/checker.png" /> </model> </models>
        </group>
    </group>
</world>
