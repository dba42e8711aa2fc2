<!-- The Solar System, newer dialect (<world>). The same scene as
     solar_system_scene.xml in the older dialect: both render the same pixels.
     Scales and distances make a picture, not an almanac. -->
<world>
    <window width="960" height="540" />
    <camera>
        <position x="0" y="30" z="36" />
        <lookAt x="0" y="-3" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="45" near="1" far="200" />
    </camera>
    <lights>
        <light type="point" posx="0" posy="0" posz="0" /> <!-- inside the Sun -->
    </lights>
    <group name="Solar System">
        <group name="Sun">
            <transform> <rotate time="40" x="0" y="1" z="0" /> <scale x="3" y="3" z="3" /> </transform>
            <models>
                <model file="models/sphere.3d">
                    <texture file="../textures/sun.png" />
                    <color>
                        <diffuse R="0" G="0" B="0" />
                        <ambient R="0" G="0" B="0" />
                        <emissive R="255" G="255" B="255" />
                    </color>
                </model>
            </models>
        </group>
        <group name="Mercury">
            <transform> <rotate angle="200" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="6" x="0" y="1" z="0" /> <translate x="4.2" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="10" x="0" y="1" z="0" /> <scale x="0.45" y="0.45" z="0.45" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/mercury.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Venus">
            <transform> <rotate angle="35" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="9" x="0" y="1" z="0" /> <translate x="5.6" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="14" x="0" y="1" z="0" /> <scale x="0.75" y="0.75" z="0.75" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/venus.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Earth">
            <transform> <rotate angle="110" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="12" x="0" y="1" z="0" /> <translate x="7.4" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="2" x="0" y="1" z="0" /> <scale x="0.8" y="0.8" z="0.8" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/earth.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            <group name="Moon">
                <transform> <rotate time="2.5" x="0" y="1" z="0" /> <translate x="1.0" y="0" z="0" /> <scale x="0.14" y="0.14" z="0.14" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/moon.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Mars">
            <transform> <rotate angle="250" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="18" x="0" y="1" z="0" /> <translate x="9.2" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="2.2" x="0" y="1" z="0" /> <scale x="0.6" y="0.6" z="0.6" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/mars.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            <group name="Phobos">
                <transform> <rotate time="1.5" x="0" y="1" z="0" /> <translate x="0.6" y="0" z="0" /> <scale x="0.07" y="0.07" z="0.07" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/moon.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Jupiter">
            <transform> <rotate angle="320" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="30" x="0" y="1" z="0" /> <translate x="12.8" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="1.2" x="0" y="1" z="0" /> <scale x="1.9" y="1.9" z="1.9" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/jupiter.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            <group name="Io">
                <transform> <rotate time="2.0" x="0" y="1" z="0" /> <translate x="1.7" y="0" z="0" /> <scale x="0.12" y="0.12" z="0.12" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/moon.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            <group name="Europa">
                <transform> <rotate time="3.2" x="0" y="1" z="0" /> <translate x="2.1" y="0" z="0" /> <scale x="0.1" y="0.1" z="0.1" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/moon.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Saturn">
            <transform> <rotate angle="150" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="45" x="0" y="1" z="0" /> <translate x="16.8" y="0" z="0" /> </transform>
            <group> <!-- the axial tilt carries the ring -->
                <transform> <rotate angle="22" x="1" y="0" z="0.3" /> </transform>
                <group>
                    <transform> <rotate time="1.4" x="0" y="1" z="0" /> <scale x="1.6" y="1.6" z="1.6" /> </transform>
                    <models>
                        <model file="models/sphere.3d">
                            <texture file="../textures/saturn.png" />
                            <color>
                                <diffuse R="204" G="204" B="204" />
                                <ambient R="51" G="51" B="51" />
                            </color>
                        </model>
                    </models>
                </group>
                <group>
                    <transform> <scale x="1.6" y="1.6" z="1.6" /> </transform>
                    <models>
                        <model file="models/ring.3d"> <texture file="../textures/ring.png" /> <color> <diffuse R="204" G="204" B="204" /> <ambient R="51" G="51" B="51" /> <emissive R="60" G="54" B="44" /> </color> </model>
                    </models>
                </group>
            </group>
            </group>
        </group>
        <group name="Uranus">
            <transform> <rotate angle="70" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="60" x="0" y="1" z="0" /> <translate x="20.4" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="1.8" x="0" y="1" z="0" /> <scale x="1.15" y="1.15" z="1.15" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/uranus.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Neptune">
            <transform> <rotate angle="215" x="0" y="1" z="0" /> </transform>
            <group> <!-- the orbit -->
            <transform> <rotate time="75" x="0" y="1" z="0" /> <translate x="23.6" y="0" z="0" /> </transform>
            <group>
                <transform> <rotate time="1.9" x="0" y="1" z="0" /> <scale x="1.1" y="1.1" z="1.1" /> </transform>
                <models>
                    <model file="models/sphere.3d">
                        <texture file="../textures/neptune.png" />
                        <color>
                            <diffuse R="204" G="204" B="204" />
                            <ambient R="51" G="51" B="51" />
                        </color>
                    </model>
                </models>
            </group>
            </group>
        </group>
        <group name="Comet"> <!-- the teapot on a Catmull-Rom orbit, facing along it -->
            <transform>
                <translate time="32" align="true">
                    <point x="26" y="1.5" z="0" />
                    <point x="14" y="3" z="12" />
                    <point x="-4" y="2" z="9" />
                    <point x="-12" y="0" z="0" />
                    <point x="-4" y="-2" z="-9" />
                    <point x="14" y="-3" z="-12" />
                </translate>
                <rotate angle="-90" x="1" y="0" z="0" />
                <scale x="0.5" y="0.5" z="0.5" />
            </transform>
            <models>
                <model file="models/teapot.3d"> <texture file="../textures/comet.png" /> <color> <diffuse R="204" G="204" B="204" /> <ambient R="51" G="51" B="51" /> <specular R="128" G="128" B="128" /> <emissive R="70" G="80" B="100" /> <shininess value="32" /> </color> </model>
            </models>
        </group>
    </group>
</world>
