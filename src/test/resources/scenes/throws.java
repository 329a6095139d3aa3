// lass test: build() throws on line 4.
public void build() {
    parameter("resolutionX", 32);
    throw new IllegalStateException("scene script gave up");
}
