<world><camera><position x="inf" y="0" z="5"/><lookAt x="0" y="0" z="0"/></camera></world>
