<world> <s<poition>,g
„z<!--ŠÁÃ‹Ý cutof/f=up></world>
