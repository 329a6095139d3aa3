// lass test scene script: a class body extending SunflowAPI (compiled by lass with Janino).
// A row of spheres of rising size over a floor, a point light and a camera, built in code.

public void build() {
    parameter("resolutionX", 64);
    parameter("resolutionY", 48);
    parameter("aa.min", 0);
    parameter("aa.max", 1);
    parameter("filter", "box");
    options(DEFAULT_OPTIONS);

    parameter("transform", Matrix4.lookAt(new Point3(0, -7, 2), new Point3(0, 0, 0.5f), new Vector3(0, 0, 1)));
    parameter("fov", 45f);
    parameter("aspect", 64f / 48f);
    camera("camera", "pinhole");
    parameter("camera", "camera");
    options(DEFAULT_OPTIONS);

    parameter("center", new Point3(-2, -4, 5));
    parameter("power", null, 1000f, 1000f, 1000f);
    light("lamp", "point");

    parameter("diffuse", null, 0.6f, 0.6f, 0.6f);
    shader("floor", "diffuse");
    parameter("center", new Point3(0, 0, 0));
    parameter("normal", new Vector3(0, 0, 1));
    geometry("floor_plane", "plane");
    parameter("shaders", "floor");
    instance("floor_plane.instance", "floor_plane");

    for (int i = 0; i < 4; i++) {
        float radius = 0.3f + 0.15f * i;
        parameter("diffuse", null, 0.2f + 0.2f * i, 0.3f, 0.9f - 0.2f * i);
        shader("ball" + i, "diffuse");
        geometry("sphere" + i, "sphere");
        parameter("transform", Matrix4.translation(-2.4f + 1.6f * i, 0, radius).multiply(Matrix4.scale(radius)));
        parameter("shaders", "ball" + i);
        instance("sphere" + i + ".instance", "sphere" + i);
    }
}
