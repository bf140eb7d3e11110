// blend.vert - the blendshape sum of paper §4.4, once per vertex per frame:
//   p = b + sum_j w_j d_j,   n = n_b + sum_j w_j dn_j
// Only the shapes with a non-zero weight are listed (active_*).  The result
// goes to a buffer by transform feedback and feeds the drawing passes.
#version 330 core
layout(location = 0) in vec3 base_position;
layout(location = 1) in vec3 base_normal;
// texel 2*(shape*vertex_count + vertex) is the position difference, +1 the
// normal difference
uniform samplerBuffer deltas;
uniform int vertex_count;
uniform int active_count;
uniform int active_shape[16];
uniform float active_weight[16];
out vec3 blended_position;
out vec3 blended_normal;

void main()
{
	vec3 p = base_position;
	vec3 n = base_normal;
	for (int k = 0; k < active_count; k++) {
		int t = 2 * (active_shape[k] * vertex_count + gl_VertexID);
		p += active_weight[k] * texelFetch(deltas, t).xyz;
		n += active_weight[k] * texelFetch(deltas, t + 1).xyz;
	}
	blended_position = p;
	blended_normal = n;
}
