# Writes OUT, a C++ source defining scenes::asset::NAME (a scenes::Asset,
# apps/scenes/src/assets.h) over the bytes of DIR/NAME.drc. One source per
# asset, so a program links only the assets its scenes refer to.
#   cmake -DDIR=... -DNAME=... -DOUT=... -P embed_asset.cmake
file(READ ${DIR}/${NAME}.drc hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REGEX REPLACE "((0x[0-9a-f][0-9a-f],){24})" "\\1\n    " bytes "${bytes}")
file(WRITE ${OUT}.tmp
"// Generated from apps/assets/${NAME}.drc by apps/assets/embed_asset.cmake: do not edit.
#include \"assets.h\"
#include \"embedded_assets.h\"

namespace scenes::asset {

namespace {
const uint8_t kBytes[] = {
    ${bytes}
};
}  // namespace

const Asset ${NAME}{\"${NAME}\", kBytes};

}  // namespace scenes::asset
")
file(RENAME ${OUT}.tmp ${OUT})
