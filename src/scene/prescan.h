/*
** prescan.h: what a scene file's bytes are checked for before libxml2 sees
** them (internal to src/scene/).
**
** libxml2 is safe against what it refuses, but some inputs cost it dearly
** before it gets to refusing them, and some are valid XML that no scene
** needs. They are refused here, from the raw bytes, with the line:
**   - a DOCTYPE in the prolog: not one entity is then ever declared or
**     expanded (entity bombs, external entities);
**   - a NUL byte: a scene is text, and libxml2 would stop reading there and
**     take the rest (any amount of it) as read;
**   - an element with more than FF_SCENE_MAX_ATTRIBUTES attributes: libxml2
**     2.9's start-tag parser checks each new attribute against all before
**     it, so 100 000 attributes take half a minute;
**   - an encoding that does not write markup as ASCII bytes (UTF-7,
**     UTF-32, EBCDIC...): the checks above read the bytes as ASCII.
** A UTF-16 file (by its byte order mark, or "<?" as 16-bit units) is
** checked through its ASCII characters.
*/
#ifndef FF_SCENE_PRESCAN_H
#define FF_SCENE_PRESCAN_H

#include <stddef.h>
#include "ff_error.h"

#define FF_SCENE_MAX_ATTRIBUTES 256

/* 0 if the file may go to libxml2; else -1 and err says why, with path and
** line. */
int ff__scene_prescan(const char *data, size_t size, const char *path, ff_error *err);

#endif
