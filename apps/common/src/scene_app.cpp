// main() of the single-scene apps; the build names the scene's factory
// (EMDAVID_SCENE_FACTORY, e.g. make_teapot), the one scene the app links.
#include "apps/common.h"
#include "scenes/catalog.h"

int main(int argc, char** argv) { return apps::scene_main(argc, argv, scenes::EMDAVID_SCENE_FACTORY); }
