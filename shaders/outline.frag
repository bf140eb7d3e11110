// outline.frag - the outline's flat colour.
#version 330 core
uniform vec3 colour;
out vec4 fragment;

void main()
{
	fragment = vec4(colour, 1.0);
}
