<!-- Hierarchy, in the older dialect (<scene>): an arm of three segments,
     each group inheriting its parent's transforms. Colours are the GL
     material of each model (0 to 1). No camera in this dialect: render-frame
     frames the scene, or takes a camera from its command line. -->
<scene>
    <lights>
        <light type="POINT" posX="2" posY="4" posZ="3" />
    </lights>
    <group name="base">
        <scale X="1.6" Y="0.2" Z="1.6" />
        <models> <model file="models/cylinder.3d" diffR="0.4" diffG="0.4" diffB="0.45" /> </models>
    </group>
    <group name="shoulder">
        <translate X="0" Y="0.2" Z="0" />
        <rotate angle="25" axisX="0" axisY="0" axisZ="1" />
        <group name="upper arm">
            <scale X="1" Y="1.6" Z="1" />
            <models> <model file="models/cylinder.3d" diffR="0.9" diffG="0.5" diffB="0.1" /> </models>
        </group>
        <group name="elbow">
            <translate X="0" Y="1.6" Z="0" />
            <rotate angle="-70" axisX="0" axisY="0" axisZ="1" />
            <group name="forearm">
                <scale X="0.8" Y="1.3" Z="0.8" />
                <models> <model file="models/cylinder.3d" diffR="0.2" diffG="0.6" diffB="0.9" /> </models>
            </group>
            <group name="hand">
                <translate X="0" Y="1.3" Z="0" />
                <scale X="0.25" Y="0.25" Z="0.25" />
                <models> <model file="models/sphere.3d" diffR="0.9" diffG="0.9" diffB="0.2" specR="1" specG="1" specB="1" shininess="60" /> </models>
            </group>
        </group>
    </group>
</scene>
