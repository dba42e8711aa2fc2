<world><group><transform><rotate time="0" x="0" y="1" z="0"/></transform></group></world>
