// @model Bad
// @param shininess 0.1..1000 = 8 log

float halve(float x) {
    float y = x;
    while (y > 1.0) {
        y = y * 0.5;
    }
    return y;
}

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    return halve(pow(max(dot(n, h), 0.0), shininess));
}
