// A closed set's names (include/sinav/base/name_table.h): every name parses back to its value,
// anything else is refused with the one message that lists the valid names.
#include "sinav/base/name_table.h"

#include <gtest/gtest.h>

#include <string>

#include "error_of.h"

namespace sinav {
namespace {

enum class Shape { kDisc, kSquare, kRing };

const NameTable<Shape>& shapes() {
  static const NameTable<Shape> names("shape", {"disc", "square", "ring"});
  return names;
}

TEST(NameTable, EveryNameParsesBackToItsValue) {
  for (size_t k = 0; k < shapes().size(); ++k) {
    const Shape s = static_cast<Shape>(k);
    EXPECT_EQ(shapes().parse(shapes().name(s)), s);
    EXPECT_STREQ(shapes().c_str(s), shapes().names()[k].c_str());
  }
  EXPECT_EQ(shapes().find("ring"), Shape::kRing);
  EXPECT_FALSE(shapes().find("Ring").has_value());  // names are exact
  EXPECT_TRUE(shapes().contains("square"));
}

TEST(NameTable, AnUnknownNameListsTheValidOnes) {
  EXPECT_EQ(test::error_of([] { shapes().parse("cube"); }),
            "unknown shape 'cube' (valid: disc, square, ring)");
  EXPECT_EQ(unknown_name_message("policy", "x.onnx", {"orca", "still"}, ", or a MODEL.pt file"),
            "unknown policy 'x.onnx' (valid: orca, still, or a MODEL.pt file)");
  EXPECT_EQ(join_names({}), "");
  EXPECT_EQ(join_names({"a"}), "a");
}

}  // namespace
}  // namespace sinav
