<scene><group><translate X="1"><point X="0"/></translate></group></scene>
