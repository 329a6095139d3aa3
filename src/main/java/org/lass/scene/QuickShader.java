package org.lass.scene;

/** The shader overrides of Sunflow's {@code -quick_*} flags: one shader for every surface. */
public enum QuickShader {
    /** Plain gray diffuse ({@code -quick_gray}). */
    GRAY("quick_gray"),
    /** Surface normals as colours ({@code -quick_normals}). */
    NORMALS("show_normals"),
    /** Surface (u, v) as colours ({@code -quick_uvs}). */
    UVS("show_uvs"),
    /** One colour per instance ({@code -quick_id}). */
    INSTANCE_ID("show_instance_id"),
    /** One colour per primitive ({@code -quick_prims}). */
    PRIMITIVE_ID("show_primitive_id"),
    /** Wireframe ({@code -quick_wire}). */
    WIREFRAME("wireframe"),
    /** Ambient occlusion with a maximum distance ({@code -quick_ambocc D}). */
    AMBIENT_OCCLUSION("ambient_occlusion");

    private final String sunflowShader;

    QuickShader(String sunflowShader) {
        this.sunflowShader = sunflowShader;
    }

    /** The Sunflow shader type name. */
    public String sunflowShader() {
        return sunflowShader;
    }
}
