<world><group><models><model file="ok.3d"><color><diffuse R="0.8" G="0.5" B="0.1"/></color></model></models></group></world>
