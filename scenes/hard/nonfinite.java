// lass hard scene script: a shader that returns non-finite radiance in part of the image.
// Left of x = -0.6 it returns NaN, right of x = 0.6 +infinity in red (finite green and blue), and
// in between an ordinary normal-shaded colour. The shader is a member class of this script; it is
// registered under a fresh plugin name on every load so that loading twice never clashes.

public static class NonFiniteShader implements Shader {
    public boolean update(ParameterList pl, SunflowAPI api) {
        return true;
    }

    public Color getRadiance(ShadingState state) {
        float x = state.getPoint().x;
        if (x < -0.6f) {
            return new Color(Float.NaN, Float.NaN, Float.NaN);
        }
        if (x > 0.6f) {
            return new Color(Float.POSITIVE_INFINITY, 0.2f, 0.1f);
        }
        float shade = 0.3f + 0.6f * Math.abs(state.getNormal().z);
        return new Color(shade, 0.5f * shade, 0.2f);
    }

    public void scatterPhoton(ShadingState state, Color power) {
    }

    public boolean isOpaque() {
        return true;
    }

    public Color getOpacity(ShadingState state) {
        return Color.WHITE;
    }
}

public void build() {
    parameter("resolutionX", 48);
    parameter("resolutionY", 36);
    parameter("aa.min", 0);
    parameter("aa.max", 2);
    parameter("filter", "gaussian");
    options(DEFAULT_OPTIONS);

    parameter("transform", Matrix4.lookAt(new Point3(0, -5, 0), new Point3(0, 0, 0), new Vector3(0, 0, 1)));
    parameter("fov", 45f);
    parameter("aspect", 48f / 36f);
    camera("camera", "pinhole");
    parameter("camera", "camera");
    options(DEFAULT_OPTIONS);

    String shaderType = PluginRegistry.shaderPlugins.generateUniqueName("lass_nonfinite");
    PluginRegistry.shaderPlugins.registerPlugin(shaderType, NonFiniteShader.class);
    shader("odd", shaderType);
    parameter("color", null, 0.1f, 0.1f, 0.15f);
    shader("dark", "constant");

    geometry("ball", "sphere");
    parameter("transform", Matrix4.scale(1.2f));
    parameter("shaders", "odd");
    instance("ball.instance", "ball");

    parameter("center", new Point3(0, 2, 0));
    parameter("normal", new Vector3(0, -1, 0));
    geometry("back", "plane");
    parameter("shaders", "dark");
    instance("back.instance", "back");
}
