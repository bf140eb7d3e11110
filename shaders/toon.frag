// toon.frag - cel shading: the half-Lambert term quantised into three tones
// (character.conf "toon T1 T2", "tones B1 B2 B3") times the material colour
// and, when TEXTURED is defined, its texture.  UNLIT (illum 0) materials keep
// their colour.  The renderer compiles one variant per combination, so that
// no fragment pays for a branch it does not take.
#version 330 core
in float v_light;
in vec2 v_uv;
uniform vec2 thresholds;
uniform vec3 tones;
uniform vec4 colour;            // Kd and opacity
uniform sampler2D map;
out vec4 fragment;

void main()
{
	vec4 albedo = colour;
#ifdef TEXTURED
	albedo *= texture(map, vec2(v_uv.x, 1.0 - v_uv.y));
#endif
#ifdef UNLIT
	float b = 1.0;
#else
	// a back face (culling off) sees the light from the other side
	float h = gl_FrontFacing ? v_light : 1.0 - v_light;
	float b = h < thresholds.x ? tones.x : h < thresholds.y ? tones.y : tones.z;
#endif
	// premultiplied alpha: see-through materials blend with ONE, 1-alpha
	fragment = vec4(albedo.rgb * (b * albedo.a), albedo.a);
}
