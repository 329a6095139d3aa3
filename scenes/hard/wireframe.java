// lass hard scene script: Sunflow's wireframe shader on a finely tessellated teapot and a sphere.
// The lines are thinner than a subpixel at 48x36 and aa 0 2, and the wireframe shader gives every
// triangle the same instance and shader, so only colour shows where the lines are.

public void build() {
    parameter("resolutionX", 48);
    parameter("resolutionY", 36);
    parameter("aa.min", 0);
    parameter("aa.max", 2);
    parameter("filter", "gaussian");
    options(DEFAULT_OPTIONS);

    parameter("transform", Matrix4.lookAt(new Point3(0, -5, 1.5f), new Point3(0, 0, 0.4f), new Vector3(0, 0, 1)));
    parameter("fov", 40f);
    parameter("aspect", 48f / 36f);
    camera("camera", "pinhole");
    parameter("camera", "camera");
    options(DEFAULT_OPTIONS);

    parameter("line", null, 1f, 0.9f, 0.3f);
    parameter("fill", null, 0.05f, 0.05f, 0.12f);
    parameter("width", 0.002f);
    shader("wire", "wireframe");

    parameter("subdivs", 5);
    parameter("smooth", true);
    geometry("pot", "teapot");
    parameter("transform", Matrix4.translation(-0.9f, 0, 0).multiply(Matrix4.rotateZ(0.5f)).multiply(Matrix4.scale(0.012f)));
    parameter("shaders", "wire");
    instance("pot.instance", "pot");

    parameter("width", 0.0005f);
    parameter("line", null, 0.3f, 1f, 0.6f);
    shader("fine_wire", "wireframe");
    parameter("subdivs", 4);
    geometry("ball", "gumbo");
    parameter("transform", Matrix4.translation(1.3f, 0.5f, -0.2f).multiply(Matrix4.scale(0.06f)));
    parameter("shaders", "fine_wire");
    instance("ball.instance", "ball");
}
