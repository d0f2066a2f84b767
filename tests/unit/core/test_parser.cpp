#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "froude/core/io/parser.hpp"
#include "froude/core/io/token_cursor.hpp"
#include "froude/core/io/writer.hpp"
#include "test_helpers.hpp"

using namespace froude;

namespace {

Dict parse(const std::string& text) { return parse_dictionary(text, "test.dict"); }

std::string error_of(const std::string& text) {
    return test::error_of([&] { parse(text); });
}

}  // namespace

TEST(Parser, HeaderNestedDictsAndScalars) {
    const auto d = parse(R"D(
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
// a comment
application icoFoam; /* block
comment */
deltaT 0.005;
n 42;
sub { a 1; inner { b "quoted word"; } }
)D");
    EXPECT_EQ(d.get<std::string>("application"), "icoFoam");
    EXPECT_DOUBLE_EQ(d.get<double>("deltaT"), 0.005);
    EXPECT_EQ(d.get<label>("n"), 42);
    EXPECT_EQ(d.sub("sub").sub("inner").get<std::string>("b"), "quoted word");
    EXPECT_EQ(d.sub("sub").sub("inner").path(), "sub / inner");
    EXPECT_EQ(d.sub("sub").at("a").pos().line, 8);
}

TEST(Parser, VectorsTensorsListsDimensions) {
    const auto d = parse(R"D(
v (1 2.5 -3e-2);
t (1 2 3 4 5 6 7 8 9);
s (1 2 3 4 5 6);
l 3(1 2 3);
u 2{4};
w (a b c);
vl ((0 0 0) (1 1 1));
dims [0 1 -1 0 0 0 0];
dims5 [0 2 -2 0 0];
)D");
    EXPECT_EQ(d.get<Vec3>("v"), Vec3(1, 2.5, -0.03));
    EXPECT_DOUBLE_EQ(d.get<Tensor>("t")[8], 9);
    EXPECT_DOUBLE_EQ(d.get<SymmTensor>("s")[3], 4);
    EXPECT_EQ(d.get<std::vector<label>>("l"), (std::vector<label>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<label>>("u"), (std::vector<label>{4, 4}));
    EXPECT_EQ(d.get<std::vector<std::string>>("w"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(d.get<std::vector<Vec3>>("vl").size(), 2u);
    EXPECT_DOUBLE_EQ(d.get<DimensionSet>("dims").exponents[2], -1);
    EXPECT_DOUBLE_EQ(d.get<DimensionSet>("dims5").exponents[1], 2);
}

TEST(Parser, WordsKeepBalancedParentheses) {
    const auto d = parse("divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U); }");
    const auto& e = d.sub("divSchemes").at("div(phi,U)");
    ASSERT_EQ(e.tokens().size(), 3u);
    EXPECT_EQ(e.tokens()[2].text, "grad(U)");
}

TEST(Parser, UniformAndNonuniformFields) {
    const auto d = parse(R"D(
a uniform (0 0 0);
b nonuniform List<scalar> 3(1 2 3);
c nonuniform List<vector> 2((1 2 3) (4 5 6));
e nonuniform List<scalar> 0();
)D");
    const auto& b = d.at("b").tokens();
    ASSERT_EQ(b.size(), 3u);
    ASSERT_EQ(b[2].kind, TokenKind::Block);
    EXPECT_EQ(b[2].block->values, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.at("c").tokens()[2].block->n_items(), 2u);
    EXPECT_EQ(d.at("e").tokens()[2].block->n_items(), 0u);
}

TEST(Parser, MacrosWithOpenFoamScoping) {
    const auto d = parse(R"D(
internalField uniform 1;
posY 3;
grading (0.5 $posY 1);
boundaryField { inlet { type fixedValue; value $internalField; } }
a { b { c 7; } x 2; }
fromTop { y $:a.b.c; z ${a.x}; }
wallBC { type noSlip; }
walls { $wallBC; extra 1; }
copy $wallBC;
nested { p 5; deeper { q $..p; } }
)D");
    EXPECT_EQ(d.get<std::vector<double>>("grading"), (std::vector<double>{0.5, 3, 1}));
    EXPECT_EQ(write_tokens(d.sub("boundaryField").sub("inlet").at("value").tokens()), "uniform 1");
    EXPECT_EQ(d.sub("fromTop").get<label>("y"), 7);
    EXPECT_EQ(d.sub("fromTop").get<label>("z"), 2);
    EXPECT_EQ(d.sub("walls").get<std::string>("type"), "noSlip");
    EXPECT_EQ(d.sub("copy").get<std::string>("type"), "noSlip");
    EXPECT_EQ(d.sub("nested").sub("deeper").get<label>("q"), 5);
}

TEST(Parser, RegexKeysExactFirstThenLastPattern) {
    const auto d = parse(R"D(
solvers {
    "(U|k|epsilon)" { solver a; }
    "(U|k).*" { solver b; }
    k { solver exact; }
}
)D");
    const auto& s = d.sub("solvers");
    EXPECT_EQ(s.sub("k").get<std::string>("solver"), "exact");
    EXPECT_EQ(s.sub("U").get<std::string>("solver"), "b");
    EXPECT_EQ(s.sub("UFinal").get<std::string>("solver"), "b");
    EXPECT_EQ(s.sub("epsilon").get<std::string>("solver"), "a");
    EXPECT_EQ(s.find("omega"), nullptr);
}

TEST(Parser, RepeatedKeysReplaceAndDictsMerge) {
    const auto d = parse("a 1; a 2; s { x 1; y 2; } s { y 3; }");
    EXPECT_EQ(d.get<label>("a"), 2);
    EXPECT_EQ(d.sub("s").get<label>("x"), 1);
    EXPECT_EQ(d.sub("s").get<label>("y"), 3);
}

TEST(Parser, IncludeSincludeIncludeEtcAndFunc) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "froude_parser_include";
    fs::create_directories(dir / "etc" / "caseDicts");
    std::ofstream(dir / "inc.dict") << "FoamFile { format ascii; }\nfromInclude 3;\n";
    std::ofstream(dir / "etc" / "caseDicts" / "shared") << "etcValue 9;\n";
    const std::string text = R"D(
#include "inc.dict"
#sinclude "missing.dict"
#includeEtc "caseDicts/shared"
functions {
#includeFunc residuals(p, U)
#includeFunc probes
}
twice $fromInclude;
)D";
    ParseOptions opts;
    opts.etc_dirs = {dir / "etc"};
    const Dict d = parse_dictionary(text, (dir / "main.dict").string(), opts);
    EXPECT_EQ(d.get<label>("fromInclude"), 3);
    EXPECT_EQ(d.get<label>("twice"), 3);
    EXPECT_FALSE(d.contains("FoamFile"));
    EXPECT_EQ(d.get<label>("etcValue"), 9);
    EXPECT_EQ(d.sub("functions").sub("residuals").get<std::string>("type"), "residuals");
    EXPECT_TRUE(d.sub("functions").contains("probes"));
    EXPECT_THROW(parse_dictionary("#include \"nope.dict\"", (dir / "m").string(), opts), InputError);
}

TEST(Parser, RemoveDirective) {
    const auto d = parse("a 1; b 2; c 3; #remove a #remove (b)");
    EXPECT_FALSE(d.contains("a"));
    EXPECT_FALSE(d.contains("b"));
    EXPECT_TRUE(d.contains("c"));
}

TEST(Parser, UnreadKeysAreReported) {
    const auto d = parse("FoamFile { format ascii; }\nnCorrectors 2;\nnCorector 3;\nsub { used 1; unused 2; }\n");
    d.get<label>("nCorrectors");
    d.sub("sub").get<label>("used");
    std::vector<const Entry*> unread;
    d.collect_unread(unread);
    ASSERT_EQ(unread.size(), 2u);
    EXPECT_EQ(unread[0]->key(), "nCorector");
    EXPECT_EQ(unread[0]->pos().line, 3);
    EXPECT_EQ(unread[1]->key_path(), "sub / unused");
}

TEST(Parser, ChoiceErrorListsChoicesAndSuggests) {
    const auto d = parse("gradSchemes { scheme lnear; }");
    try {
        d.sub("gradSchemes").get_choice("scheme", {"linear", "upwind", "vanLeer"});
        FAIL();
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("test.dict:1:22: unknown scheme 'lnear'"), std::string::npos) << m;
        EXPECT_NE(m.find("gradSchemes / scheme"), std::string::npos) << m;
        EXPECT_NE(m.find("valid choices: linear, upwind, vanLeer"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'linear'?"), std::string::npos) << m;
    }
}

// The text of error messages is part of the contract: each malformed input names file:line and
// says what was expected.
TEST(ParserErrors, MissingSemicolon) {
    EXPECT_EQ(error_of("a 1\n}"), "error: test.dict:2:1: missing ';' after the value of 'a' (found '}')\n"
                                  "  in a\n  expected ';' before '}'");
}
TEST(ParserErrors, MissingSemicolonAtEnd) {
    EXPECT_NE(error_of("a 1").find("test.dict:1:1: missing ';' after the value of 'a'"), std::string::npos);
}
TEST(ParserErrors, UnclosedBrace) {
    EXPECT_EQ(error_of("\nsub\n{\n  a 1;\n"),
              "error: test.dict:2:1: unbalanced braces: dictionary 'sub' is never closed\n  in sub\n"
              "  expected '}' before the end of the file");
}
TEST(ParserErrors, ExtraClosingBrace) {
    EXPECT_EQ(error_of("a 1;\n}\n"), "error: test.dict:2:1: unbalanced braces: '}' without a matching '{'");
}
TEST(ParserErrors, UnknownMacroSuggests) {
    const std::string m = error_of("internalField 1;\nv $internalFeld;");
    EXPECT_NE(m.find("test.dict:2:3: unknown macro $internalFeld"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean '$internalField'?"), std::string::npos) << m;
}
TEST(ParserErrors, WrongListLength) {
    const std::string m = error_of("a nonuniform List<scalar> 3(1 2);");
    EXPECT_NE(m.find("list has 2 items but its size says 3"), std::string::npos) << m;
}
TEST(ParserErrors, WrongLabelListLength) {
    const auto d = parse("l 3(1 2);");
    try {
        d.get<std::vector<label>>("l");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("a list of 3 items as its size says (it has 2)"), std::string::npos)
            << e.what();
    }
}
TEST(ParserErrors, BadDimensionSet) {
    const auto d = parse("dimensions [0 1 -1];");
    try {
        d.get<DimensionSet>("dimensions");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected a dimension set [M L T Theta N I J] of 5 or 7 numbers"),
                  std::string::npos)
            << e.what();
    }
}
TEST(ParserErrors, BadVector) {
    const auto d = parse("v (1 2);");
    try {
        d.get<Vec3>("v");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected a vector of 3 numbers in parentheses, found ')'"),
                  std::string::npos)
            << e.what();
    }
}
TEST(ParserErrors, UnbalancedParenthesis) {
    EXPECT_NE(error_of("a (1 2]; ").find("unbalanced ']' in the value of 'a'"), std::string::npos);
}
TEST(ParserErrors, UnterminatedString) {
    EXPECT_NE(error_of("a \"abc;\n").find("unterminated string"), std::string::npos);
}
TEST(ParserErrors, UnterminatedComment) {
    EXPECT_EQ(error_of("a 1;\n/* never closed"), "error: test.dict:2:1: unterminated /* comment\n  expected */ before the end of the file");
}
TEST(ParserErrors, CodeIsRejected) {
    EXPECT_NE(error_of("a #calc \"1+2\";").find("not accepted inside a value"), std::string::npos);
    EXPECT_NE(error_of("#codeStream { }").find("input files are data"), std::string::npos);
}
TEST(ParserErrors, UnknownDirectiveSuggests) {
    const std::string m = error_of("#inclde \"x\"");
    EXPECT_NE(m.find("unknown directive #inclde"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean '#include'?"), std::string::npos) << m;
}
TEST(ParserErrors, MissingKeySuggests) {
    const auto d = parse("endTme 1;");
    try {
        d.get<double>("endTime");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing required key 'endTime'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("did you mean 'endTme'?"), std::string::npos) << e.what();
    }
}
TEST(ParserErrors, BadRegexKey) {
    EXPECT_NE(error_of("\"(unclosed\" 1;").find("invalid regular expression key"), std::string::npos);
    EXPECT_NE(error_of("\"d.**\" 1;").find("two repetition operators in a row"), std::string::npos);
}

TEST(Parser, RemoveLeavesPatternsThatMatch) {
    const auto d = parse("\"a.*\" 1; a 2; #remove a");
    EXPECT_EQ(d.size(), 1u);              // the literal 'a' is gone
    EXPECT_EQ(d.get<label>("ab"), 1);     // the pattern stays
    EXPECT_EQ(d.get<label>("a"), 1);      // and now answers for 'a'
}

TEST(Writer, ScalarsAsAStreamWritesThem) {
    for (double v : {0.0, 1.0, -2.5, 0.005, 1e-05, 123456.0, 1234567.0, 0.1 + 0.2, 1.0 / 3.0, -1e300, 5e-324}) {
        for (int p : {1, 6, 12, 17}) {
            std::ostringstream os;
            os.precision(p);
            os << v;
            EXPECT_EQ(format_scalar(v, p), os.str()) << v << " at precision " << p;
        }
    }
}

TEST(DidYouMean, TranspositionsAreOneTypo) {
    EXPECT_EQ(edit_distance("PGC", "PCG"), 1);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
    EXPECT_EQ(did_you_mean("PGC", {"PCG", "PBiCGStab", "smoothSolver"}), "PCG");
    EXPECT_EQ(did_you_mean("xyz", {"PCG", "PBiCGStab"}), "");
}
