// toon.vert - the blended vertex (blend.vert's output) to the screen, with
// the half-Lambert term 0.5 + 0.5 n.l computed here, per vertex, so that
// the fragment shader only quantises it (llvmpipe pays for every
// per-fragment operation; the meshes are dense enough not to show it).
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
uniform mat4 view_projection;
uniform vec3 light_direction;   // normalised, towards the light
out float v_light;
out vec2 v_uv;

void main()
{
	gl_Position = view_projection * vec4(position, 1.0);
	v_light = 0.5 + 0.5 * dot(normalize(normal), light_direction);
	v_uv = uv;
}
