<?xml version="1.0" encoding="UTF-7"?>
+ADw-world+AD4-+ADw-/world+AD4-
