// toon.frag - cel shading: the half-Lambert term 0.5 + 0.5 n.l quantised
// into three tones (character.conf "toon T1 T2", "tones B1 B2 B3") times the
// material colour and texture.  Unlit materials (illum 0) keep their colour.
#version 330 core
in vec3 v_normal;
in vec2 v_uv;
uniform vec3 light_direction;   // normalised, towards the light
uniform vec2 thresholds;
uniform vec3 tones;
uniform vec4 colour;            // Kd and opacity
uniform bool textured;
uniform bool unlit;
uniform sampler2D map;
out vec4 fragment;

void main()
{
	vec4 albedo = colour;
	if (textured)
		albedo *= texture(map, vec2(v_uv.x, 1.0 - v_uv.y));
	float b = 1.0;
	if (!unlit) {
		vec3 n = normalize(gl_FrontFacing ? v_normal : -v_normal);
		float h = 0.5 + 0.5 * dot(n, light_direction);
		b = h < thresholds.x ? tones.x : h < thresholds.y ? tones.y : tones.z;
	}
	// premultiplied alpha: see-through materials blend with ONE, 1-alpha
	fragment = vec4(albedo.rgb * b * albedo.a, albedo.a);
}
