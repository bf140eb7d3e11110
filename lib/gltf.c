/* gltf.c - glTF 2.0 / VRM characters (see gltf.h). */
#include "gltf.h"

#include "character.h"
#include "die.h"

void gltf_load_character(struct character *ch, const char *path)
{
	(void)ch;
	die_input(path, 0, "glTF is not supported yet");
}
