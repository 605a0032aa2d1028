# Writes OUTPUT, a C++ source that defines `const std::string_view sinav::assets::NAME` holding
# the bytes of INPUT (sinav embeds the HTML replay's page and script this way, so the binary
# needs no files at run time). Usage: cmake -DINPUT=f -DOUTPUT=f.cc -DNAME=id -P embed_asset.cmake
get_filename_component(asset "${INPUT}" NAME)
file(READ "${INPUT}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
string(REPEAT "'\\\\x..'," 16 line)  # 16 bytes per line
string(REGEX REPLACE "(${line})" "\\1\n    " bytes "${bytes}")
file(WRITE "${OUTPUT}"
     "// Generated from src/viz/assets/${asset} by cmake/embed_asset.cmake; edit the asset, not this file.\n"
     "#include <string_view>\n\n"
     "namespace sinav::assets {\n"
     "namespace {\n"
     "const char kBytes[] = {\n    ${bytes}'\\0'};\n"
     "}  // namespace\n"
     "extern const std::string_view ${NAME};\n"
     "const std::string_view ${NAME}(kBytes, sizeof(kBytes) - 1);\n"
     "}  // namespace sinav::assets\n")
