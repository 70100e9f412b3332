// @model Ward, anisotropic
// @returns brdf
// @param alpha_x 0.05..0.5 = 0.1 linear
// @param alpha_y 0.05..0.5 = 0.3 linear
//
// Ward's anisotropic lobe, in Walter's normalization ("Notes on the Ward BRDF", 2005):
// f = exp(-((H.X / alpha_x)^2 + (H.Y / alpha_y)^2) / (H.N)^2) / (4 pi alpha_x alpha_y sqrt(N.L N.V)),
// a BRDF (`@returns brdf`: the floor lights it f N.L). It takes the tangent frame x, y after h:
// the highlight stretches along the tangent whose alpha is larger (on the floor x is +x and y
// is +z, so alpha_x > alpha_y draws it out sideways).

const PI: f32 = 3.141592653589793;

fn specular(n: vec3<f32>, l: vec3<f32>, v: vec3<f32>, h: vec3<f32>, x: vec3<f32>, y: vec3<f32>, alpha_x: f32, alpha_y: f32) -> f32 {
    let nl = dot(n, l);
    let nv = dot(n, v);
    let nh = dot(n, h);
    if (nl <= 0.0 || nv <= 0.0 || nh <= 0.0) {
        return 0.0;
    }
    let sx = dot(h, x) / alpha_x;
    let sy = dot(h, y) / alpha_y;
    let exponent = -(sx * sx + sy * sy) / (nh * nh);
    return exp(exponent) / (4.0 * PI * alpha_x * alpha_y * sqrt(nl * nv));
}
