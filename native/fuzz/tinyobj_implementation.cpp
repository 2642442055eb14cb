// tinyobjloader's implementation, from the same Debian header (2.0.0~rc10) that the product's
// libtinyobjloader.so is built from, compiled here so that the sanitizers and libFuzzer's
// coverage see inside it.
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
