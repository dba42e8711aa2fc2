<!-- The Solar System, older dialect (<scene>): the same scene as
     solar_system.xml. Materials are GL's defaults here, which the newer file
     states (204/255 = 0.8 diffuse, 51/255 = 0.2 ambient). No <camera> in this
     dialect: render-frame takes the camera from the command line. -->
<scene>
    <lights>
        <light type="POINT" posX="0" posY="0" posZ="0" />
    </lights>
    <group name="Solar System">
        <group name="Sun">
            <rotate time="40" axisX="0" axisY="1" axisZ="0" />
            <scale X="3" Y="3" Z="3" />
            <models>
                <model file="models/sphere.3d" texture="../textures/sun.png" diffR="0" diffG="0" diffB="0" ambR="0" ambG="0" ambB="0" emiR="1" emiG="1" emiB="1" />
            </models>
        </group>
        <group name="Mercury">
            <rotate angle="200" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="6" axisX="0" axisY="1" axisZ="0" />
            <translate X="4.2" Y="0" Z="0" />
            <group>
                <rotate time="10" axisX="0" axisY="1" axisZ="0" />
                <scale X="0.45" Y="0.45" Z="0.45" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/mercury.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Venus">
            <rotate angle="35" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="9" axisX="0" axisY="1" axisZ="0" />
            <translate X="5.6" Y="0" Z="0" />
            <group>
                <rotate time="14" axisX="0" axisY="1" axisZ="0" />
                <scale X="0.75" Y="0.75" Z="0.75" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/venus.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Earth">
            <rotate angle="110" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="12" axisX="0" axisY="1" axisZ="0" />
            <translate X="7.4" Y="0" Z="0" />
            <group>
                <rotate time="2" axisX="0" axisY="1" axisZ="0" />
                <scale X="0.8" Y="0.8" Z="0.8" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/earth.png" />
                </models>
            </group>
            <group name="Moon">
                <rotate time="2.5" axisX="0" axisY="1" axisZ="0" />
                <translate X="1.0" Y="0" Z="0" />
                <scale X="0.14" Y="0.14" Z="0.14" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/moon.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Mars">
            <rotate angle="250" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="18" axisX="0" axisY="1" axisZ="0" />
            <translate X="9.2" Y="0" Z="0" />
            <group>
                <rotate time="2.2" axisX="0" axisY="1" axisZ="0" />
                <scale X="0.6" Y="0.6" Z="0.6" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/mars.png" />
                </models>
            </group>
            <group name="Phobos">
                <rotate time="1.5" axisX="0" axisY="1" axisZ="0" />
                <translate X="0.6" Y="0" Z="0" />
                <scale X="0.07" Y="0.07" Z="0.07" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/moon.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Jupiter">
            <rotate angle="320" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="30" axisX="0" axisY="1" axisZ="0" />
            <translate X="12.8" Y="0" Z="0" />
            <group>
                <rotate time="1.2" axisX="0" axisY="1" axisZ="0" />
                <scale X="1.9" Y="1.9" Z="1.9" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/jupiter.png" />
                </models>
            </group>
            <group name="Io">
                <rotate time="2.0" axisX="0" axisY="1" axisZ="0" />
                <translate X="1.7" Y="0" Z="0" />
                <scale X="0.12" Y="0.12" Z="0.12" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/moon.png" />
                </models>
            </group>
            <group name="Europa">
                <rotate time="3.2" axisX="0" axisY="1" axisZ="0" />
                <translate X="2.1" Y="0" Z="0" />
                <scale X="0.1" Y="0.1" Z="0.1" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/moon.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Saturn">
            <rotate angle="150" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="45" axisX="0" axisY="1" axisZ="0" />
            <translate X="16.8" Y="0" Z="0" />
            <group>
                <rotate angle="22" axisX="1" axisY="0" axisZ="0.3" />
                <group>
                    <rotate time="1.4" axisX="0" axisY="1" axisZ="0" />
                    <scale X="1.6" Y="1.6" Z="1.6" />
                    <models>
                        <model file="models/sphere.3d" texture="../textures/saturn.png" />
                    </models>
                </group>
                <group>
                    <scale X="1.6" Y="1.6" Z="1.6" />
                    <models> <model file="models/ring.3d" texture="../textures/ring.png" emiR="0.23529411764705882" emiG="0.21176470588235294" emiB="0.17254901960784313" /> </models>
                </group>
            </group>
            </group>
        </group>
        <group name="Uranus">
            <rotate angle="70" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="60" axisX="0" axisY="1" axisZ="0" />
            <translate X="20.4" Y="0" Z="0" />
            <group>
                <rotate time="1.8" axisX="0" axisY="1" axisZ="0" />
                <scale X="1.15" Y="1.15" Z="1.15" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/uranus.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Neptune">
            <rotate angle="215" axisX="0" axisY="1" axisZ="0" />
            <group> <!-- the orbit -->
            <rotate time="75" axisX="0" axisY="1" axisZ="0" />
            <translate X="23.6" Y="0" Z="0" />
            <group>
                <rotate time="1.9" axisX="0" axisY="1" axisZ="0" />
                <scale X="1.1" Y="1.1" Z="1.1" />
                <models>
                    <model file="models/sphere.3d" texture="../textures/neptune.png" />
                </models>
            </group>
            </group>
        </group>
        <group name="Comet">
            <translate time="32" align="true">
                <point X="26" Y="1.5" Z="0" />
                <point X="14" Y="3" Z="12" />
                <point X="-4" Y="2" Z="9" />
                <point X="-12" Y="0" Z="0" />
                <point X="-4" Y="-2" Z="-9" />
                <point X="14" Y="-3" Z="-12" />
            </translate>
            <rotate angle="-90" axisX="1" axisY="0" axisZ="0" />
            <scale X="0.5" Y="0.5" Z="0.5" />
            <models> <model file="models/teapot.3d" texture="../textures/comet.png" specR="0.50196078431372549" specG="0.50196078431372549" specB="0.50196078431372549" emiR="0.27450980392156865" emiG="0.31372549019607843" emiB="0.39215686274509803" shininess="32" /> </models>
        </group>
    </group>
</scene>
