// An empty program that a layer library is linked into whole (src/CMakeLists.txt,
// TEXFILTER_LAYER_LINK_CHECK): it links only if the layer calls nothing outside the layers it names.
int main() { return 0; }
