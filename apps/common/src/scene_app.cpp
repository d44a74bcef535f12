// main() of the single-scene apps; the build names the scene (EMDAVID_SCENE).
#include "apps/common.h"

int main(int argc, char** argv) { return apps::scene_main(argc, argv, EMDAVID_SCENE); }
