// @model Bad
// @param shininess 0.1..1000 = 8 log

layout(location = 0) out vec4 color;

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    return pow(max(dot(n, h), 0.0), shininess);
}

void main() {
    color = vec4(specular(vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), 8.0));
}
