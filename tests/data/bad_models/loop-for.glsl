// @model Bad
// @param shininess 0.1..1000 = 8 log

float specular(vec3 n, vec3 l, vec3 v, vec3 h, float shininess) {
    float sum = 0.0;
    for (int i = 0; i < 4; i++) {
        sum += pow(max(dot(n, h), 0.0), shininess);
    }
    return sum / 4.0;
}
