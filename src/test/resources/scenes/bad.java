// lass test: a compile error on line 5, column 5 (an undefined method).
public void build() {
    parameter("resolutionX", 32);
    parameter("resolutionY", 24);
    noSuchMethod(42);
    options(DEFAULT_OPTIONS);
}
