<scene><group><color R="red"/></group></scene>
