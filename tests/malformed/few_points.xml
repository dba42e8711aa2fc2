<world><group><transform><translate time="5"><point x="0"/><point x="1"/><point x="2"/></translate></transform></group></world>
