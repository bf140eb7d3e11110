// outline.vert - the inverted hull: each vertex pushed out along its normal
// by a constant width in pixels (measured on the screen, so that near and
// far parts get the same line); drawn with front faces culled, only the
// rim around the silhouette and creases stays visible.
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
uniform vec2 viewport;          // pixels
uniform float width;            // pixels

void main()
{
	vec4 c = view_projection * vec4(position, 1.0);
	vec2 d = (mat3(view_projection) * normal).xy * viewport;
	float len = length(d);
	if (len > 1e-12)
		c.xy += d / len * (2.0 * width / viewport) * c.w;
	gl_Position = c;
}
