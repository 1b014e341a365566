// The template printer: substitution, indentation, blocks, alignment and misuse.
#include "emit/printer.h"

#include <gtest/gtest.h>

namespace kse {
namespace {

TEST(Printer, SubstitutesVariablesAndDollars) {
  Printer p;
  p.Print({{"name", "x"}, {"type", "int"}}, "$type$ $name$ = 1;  // costs $$5\n");
  EXPECT_EQ(p.text(), "int x = 1;  // costs $5\n");
}

TEST(Printer, IndentsEveryNonEmptyLineIncludingSubstitutedOnes) {
  Printer p;
  p.Block({{"body", "a();\nb();"}}, "void f() {\n", [&] { p.Print({{"body", "a();\nb();"}}, "$body$\n\nc();\n"); },
          "}\n");
  EXPECT_EQ(p.text(), "void f() {\n  a();\n  b();\n\n  c();\n}\n");
}

TEST(Printer, NestedBlocksStayBalanced) {
  Printer p;
  p.Block({}, "namespace n {\n", [&] { p.Block({}, "struct S {\n", [&] { p.Print("int x;\n"); }, "};\n"); }, "}\n");
  EXPECT_EQ(p.text(), "namespace n {\n  struct S {\n    int x;\n  };\n}\n");
}

TEST(PrinterDeathTest, MissingVariableIsAProgrammerError) {
  EXPECT_DEATH({
    Printer p;
    p.Print({{"a", "1"}}, "$a$ $b$\n");
  }, "template variable 'b' is not defined");
}

TEST(PrinterDeathTest, OutdentWithoutIndentIsAProgrammerError) {
  EXPECT_DEATH({
    Printer p;
    p.Outdent();
  }, "Outdent without Indent");
}

TEST(Printer, ExpandTemplateReportsTheMissingName) {
  std::string out;
  std::string missing;
  EXPECT_FALSE(ExpandTemplate("x $nope$", {}, &out, &missing));
  EXPECT_EQ(missing, "nope");
  out.clear();
  EXPECT_FALSE(ExpandTemplate("x $ y", {}, &out, &missing));
  EXPECT_EQ(missing, "$");
}

TEST(Printer, AlignColumnsPadsAllButTheLastCell) {
  EXPECT_EQ(AlignColumns({{"{1,", "2,", "f},"}, {"{10,", "20,", "g},"}, {"// x"}}),
            "{1,  2,  f},\n{10, 20, g},\n// x\n");
}

}  // namespace
}  // namespace kse
