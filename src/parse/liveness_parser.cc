// ParseLiveness: per-line ANTLR parse with our own error reporting, then the transformer to LiveExpr.
#include "parse/liveness_parser.h"

#include <antlr4-runtime.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "LivenessLexer.h"
#include "LivenessParser.h"
#include "parse/liveness_checks.h"
#include "parse/utf8.h"

namespace kse {
namespace {

using kse_grammar::LivenessLexer;
using kse_grammar::LivenessParser;

/// One line of the file, with the byte column of each code point (ANTLR counts code points).
struct LineText {
  std::string file;
  int number = 0;
  std::string text;
  std::vector<int> byte_of_code_point;  // size = code points + 1

  SourceLocation At(size_t code_point) const {
    const size_t i = std::min(code_point, byte_of_code_point.size() - 1);
    return SourceLocation{number, byte_of_code_point[i] + 1};
  }
  SourceRange Range(size_t first_code_point, size_t end_code_point) const {
    return SourceRange{file, At(first_code_point), At(end_code_point)};
  }
  SourceRange ByteRange(int first_byte, int end_byte) const {
    return SourceRange{file, {number, first_byte + 1}, {number, end_byte + 1}};
  }
};

/// The first error found on a line (lexer or parser, whichever is leftmost).
struct LineError {
  SourceRange range;
  std::string message;
};

void Keep(std::optional<LineError>& slot, LineError error) {
  if (!slot || error.range.begin.column < slot->range.begin.column) slot = std::move(error);
}

std::string FoundText(antlr4::Token* token) {
  if (token == nullptr || token->getType() == antlr4::Token::EOF) return "end of line";
  return "'" + token->getText() + "'";
}

/// "a term", "an operator", "'='" ... joined as "x, y or z".
std::string ExpectedText(const antlr4::misc::IntervalSet& set, const antlr4::dfa::Vocabulary& vocabulary) {
  std::vector<size_t> types;
  for (ssize_t t : set.toList()) types.push_back(static_cast<size_t>(t));
  auto has = [&](const std::string& literal) {
    return std::any_of(types.begin(), types.end(), [&](size_t t) { return vocabulary.getLiteralName(t) == literal; });
  };
  std::vector<std::string> phrases;
  const bool term = std::find(types.begin(), types.end(), LivenessParser::NAME) != types.end() && has("'('");
  const bool op = has("'.'") && has("'||'");
  if (term) phrases.push_back("a term");
  if (op) phrases.push_back("an operator");
  for (size_t t : types) {
    const std::string literal = vocabulary.getLiteralName(t);
    if (term && (t == LivenessParser::NAME || literal == "'('" || literal == "'['" || literal == "'|'")) continue;
    if (op && (literal == "'.'" || literal == "'|'" || literal == "'||'" || literal == "'*'" || literal == "'+'")) {
      continue;
    }
    if (op && t == LivenessParser::FOREVER) continue;
    if (t == antlr4::Token::EOF || t == LivenessParser::NEWLINE) {
      phrases.push_back("end of line");
    } else if (t == LivenessParser::NAME) {
      phrases.push_back("a name");
    } else if (t == LivenessParser::NUMBER) {
      phrases.push_back("a number");
    } else if (t == LivenessParser::FOREVER) {
      phrases.push_back("'~'");
    } else if (!literal.empty()) {
      phrases.push_back(literal);
    }
  }
  phrases.erase(std::unique(phrases.begin(), phrases.end()), phrases.end());
  std::string out;
  for (size_t i = 0; i < phrases.size(); ++i) {
    if (i > 0) out += i + 1 == phrases.size() ? " or " : ", ";
    out += phrases[i];
  }
  return out.empty() ? "something else" : out;
}

/// Replaces ANTLR's console reporting: remembers the first error of the line as our Diagnostic text.
class ParserErrors : public antlr4::DefaultErrorStrategy {
 public:
  ParserErrors(const LineText& line, std::optional<LineError>& slot) : line_(line), slot_(slot) {}

 protected:
  void reportNoViableAlternative(antlr4::Parser* parser, const antlr4::NoViableAltException& e) override {
    Record(parser, e.getOffendingToken(), parser->getExpectedTokens());
  }
  void reportInputMismatch(antlr4::Parser* parser, const antlr4::InputMismatchException& e) override {
    Record(parser, e.getOffendingToken(), e.getExpectedTokens());
  }
  void reportFailedPredicate(antlr4::Parser*, const antlr4::FailedPredicateException& e) override {
    Record(e.getOffendingToken(), "unexpected " + FoundText(e.getOffendingToken()));
  }
  void reportUnwantedToken(antlr4::Parser* parser) override {
    if (inErrorRecoveryMode(parser)) return;
    beginErrorCondition(parser);
    Record(parser, parser->getCurrentToken(), getExpectedTokens(parser));
  }
  void reportMissingToken(antlr4::Parser* parser) override {
    if (inErrorRecoveryMode(parser)) return;
    beginErrorCondition(parser);
    Record(parser, parser->getCurrentToken(), getExpectedTokens(parser));
  }

 private:
  /// "expected X, found Y", with the two places where ANTLR's expected set misleads made plain.
  void Record(antlr4::Parser* parser, antlr4::Token* token, const antlr4::misc::IntervalSet& expected) {
    std::string what = ExpectedText(expected, parser->getVocabulary());
    if (token != nullptr && token->getTokenIndex() == 0) {
      what = "a formula 'name = expression'";
    } else if (token != nullptr && token->getTokenIndex() > 0 &&
               parser->getTokenStream()->get(token->getTokenIndex() - 1)->getText() == "=") {
      what = "a term";  // `expression?` makes ANTLR expect only the end after '='
    } else if (what == "end of line" && token != nullptr && token->getTokenIndex() > 0) {
      what = "an operator or end of line";  // after a complete term
    }
    Record(token, "expected " + what + ", found " + FoundText(token));
  }

  void Record(antlr4::Token* token, std::string message) {
    SourceRange range = line_.Range(line_.byte_of_code_point.size() - 1, line_.byte_of_code_point.size() - 1);
    if (token != nullptr && token->getType() != antlr4::Token::EOF) {
      range = line_.Range(token->getStartIndex(), token->getStopIndex() + 1);
    }
    Keep(slot_, LineError{range, std::move(message)});
  }

  const LineText& line_;
  std::optional<LineError>& slot_;
};

/// Lexer errors: a character no token starts with.
class LexerErrors : public antlr4::BaseErrorListener {
 public:
  LexerErrors(const LineText& line, std::optional<LineError>& slot) : line_(line), slot_(slot) {}
  void syntaxError(antlr4::Recognizer*, antlr4::Token*, size_t, size_t position, const std::string&,
                   std::exception_ptr) override {
    const SourceLocation at = line_.At(position);
    const SourceLocation end = line_.At(position + 1);
    const std::string ch =
        line_.text.substr(static_cast<size_t>(at.column - 1), static_cast<size_t>(end.column - at.column));
    Keep(slot_, LineError{SourceRange{line_.file, at, end}, "unexpected character " + DescribeCharacter(ch)});
  }

 private:
  const LineText& line_;
  std::optional<LineError>& slot_;
};

/// Builds LiveExpr from the parse tree of one line; reports mixed operators and excessive nesting.
class Transformer {
 public:
  Transformer(const LineText& line, DiagnosticSink& sink) : line_(line), sink_(sink) {}

  /// False when the expression is not usable (an error was reported).
  bool Expression(LivenessParser::ExpressionContext* ctx, LiveExpr& out) {
    const auto terms = ctx->term();
    const auto ops = ctx->op();
    if (ops.empty()) return Term(terms[0], out);
    const std::string first_op = ops[0]->getText();
    bool ok = true;
    for (auto* op : ops) {
      if (op->getText() != first_op) {
        ReportMixed(ctx, first_op, op);
        ok = false;  // still built below, so the checks see its references
        break;
      }
    }
    out.kind = first_op == "."   ? LiveExpr::Kind::kSequence
               : first_op == "|" ? LiveExpr::Kind::kChoice
                                 : LiveExpr::Kind::kParallel;
    out.range = Range(ctx);
    for (auto* t : terms) {
      out.operands.emplace_back();
      ok = Term(t, out.operands.back()) && ok;
    }
    return ok;
  }

 private:
  bool Term(LivenessParser::TermContext* ctx, LiveExpr& out) {
    // Suffixes wrap the primary, so they count towards the nesting of everything inside it.
    const int suffixes = static_cast<int>(ctx->suffix().size());
    if (depth_ + suffixes > kMaxLivenessNesting) return TooDeep(Range(ctx));
    depth_ += suffixes;
    const bool ok = Primary(ctx->primary(), out);
    depth_ -= suffixes;
    if (!ok) return false;
    const SourceLocation begin = out.range.begin;
    for (auto* suffix : ctx->suffix()) {
      LiveExpr inner = std::move(out);
      out = LiveExpr{};
      const std::string text = suffix->getText();
      out.kind = text == "*"   ? LiveExpr::Kind::kZeroOrMore
                 : text == "+" ? LiveExpr::Kind::kOneOrMore
                               : LiveExpr::Kind::kForever;
      out.omega = text != "~" && out.kind == LiveExpr::Kind::kForever;
      out.range = SourceRange{line_.file, begin, line_.At(suffix->getStop()->getStopIndex() + 1)};
      out.operands.push_back(std::move(inner));
    }
    return true;
  }

  bool Primary(LivenessParser::PrimaryContext* ctx, LiveExpr& out) {
    out.range = Range(ctx);
    if (auto* name = dynamic_cast<LivenessParser::NameContext*>(ctx)) {
      out.kind = LiveExpr::Kind::kName;
      out.name = name->NAME()->getText();
      return true;
    }
    if (depth_ + 1 > kMaxLivenessNesting) return TooDeep(out.range);
    ++depth_;
    const bool ok = Composite(ctx, out);
    --depth_;
    return ok;
  }

  bool Composite(LivenessParser::PrimaryContext* ctx, LiveExpr& out) {
    out.operands.emplace_back();
    if (auto* group = dynamic_cast<LivenessParser::GroupContext*>(ctx)) {
      out.kind = LiveExpr::Kind::kGroup;
      return Expression(group->expression(), out.operands[0]);
    }
    if (auto* option = dynamic_cast<LivenessParser::OptionContext*>(ctx)) {
      out.kind = LiveExpr::Kind::kOption;
      return Expression(option->expression(), out.operands[0]);
    }
    auto* copies = dynamic_cast<LivenessParser::CopiesContext*>(ctx);
    out.kind = LiveExpr::Kind::kParallelCopies;
    if (!Term(copies->term(), out.operands[0])) return false;
    if (out.operands[0].kind != LiveExpr::Kind::kForever) {
      sink_.Error(out.operands[0].range, "expected a forever term inside '|...|n', found '" +
                                             LiveExprText(out.operands[0]) + "'; write '|" +
                                             LiveExprText(out.operands[0]) + "~|n'");
      return false;
    }
    const std::string digits = copies->NUMBER()->getText();
    const SourceRange number_range = Range(copies->NUMBER()->getSymbol());
    if (digits.size() > 6 || std::stoi(digits) > kMaxParallelCopies || std::stoi(digits) < 1) {
      sink_.Error(number_range,
                  "expected between 1 and " + std::to_string(kMaxParallelCopies) + " parallel copies, found " + digits);
      return false;
    }
    out.copies = std::stoi(digits);
    return true;
  }

  void ReportMixed(LivenessParser::ExpressionContext* ctx, const std::string& first, LivenessParser::OpContext* other) {
    const auto terms = ctx->term();
    const auto ops = ctx->op();
    std::vector<std::string> texts;
    for (auto* t : terms) {
      LiveExpr e;
      Transformer quiet(line_, scratch_);
      texts.push_back(quiet.Term(t, e) ? LiveExprText(e) : t->getText());
    }
    auto reading = [&](const std::string& tight) {
      std::string out;
      size_t i = 0;
      while (i < texts.size()) {
        size_t j = i;
        while (j < ops.size() && ops[j]->getText() == tight) ++j;
        if (j > i) out += '(';
        for (size_t k = i; k <= j; ++k) {
          if (k > i) out += tight;
          out += texts[k];
        }
        if (j > i) out += ')';
        if (j < ops.size()) out += ops[j]->getText();
        i = j + 1;
      }
      return out;
    };
    const std::string second = other->getText();
    // A huge formula must not give a message of megabytes: the readings are cut after kMaxReading.
    constexpr size_t kMaxReading = 120;
    auto shown = [&](const std::string& tight) {
      std::string text = reading(tight);
      return text.size() <= kMaxReading ? text : text.substr(0, kMaxReading) + "...";
    };
    sink_.Error(Range(other), "operators '" + first + "' and '" + second +
                                  "' are mixed without parentheses (kse gives them no precedence); write '" +
                                  shown(first) + "' or '" + shown(second) + "'");
  }

  bool TooDeep(const SourceRange& range) {
    if (!reported_depth_) {
      sink_.Error(range, "formula nests deeper than " + std::to_string(kMaxLivenessNesting) + " levels");
      reported_depth_ = true;
    }
    return false;
  }

  SourceRange Range(antlr4::ParserRuleContext* ctx) const {
    return line_.Range(ctx->getStart()->getStartIndex(), ctx->getStop()->getStopIndex() + 1);
  }
  SourceRange Range(antlr4::Token* token) const {
    return line_.Range(token->getStartIndex(), token->getStopIndex() + 1);
  }

  const LineText& line_;
  DiagnosticSink& sink_;
  DiagnosticSink scratch_;
  int depth_ = 0;
  bool reported_depth_ = false;
};

/// Checks brackets before ANTLR sees the line: clear messages for unbalanced or mismatched brackets,
/// and a bound on nesting so a 10 000-deep formula cannot overflow the parser's stack.
bool CheckBrackets(const LineText& line, size_t length, DiagnosticSink& sink) {
  struct Open {
    char c;
    int column;
  };
  std::vector<Open> stack;
  const std::string& s = line.text;
  bool expect_term = false;
  for (size_t i = 0; i < length; ++i) {
    const char c = s[i];
    const int col = static_cast<int>(i);
    if (c == ' ' || c == '\t') continue;
    if (c == '(' || c == '[' || (c == '|' && expect_term && !(i + 1 < length && s[i + 1] == '|'))) {
      stack.push_back(Open{c, col});
      expect_term = true;
      if (static_cast<int>(stack.size()) > kMaxLivenessNesting) {
        sink.Error(line.ByteRange(col, col + 1),
                   "formula nests deeper than " + std::to_string(kMaxLivenessNesting) + " levels");
        return false;
      }
    } else if (c == ')' || c == ']') {
      const char want = c == ')' ? '(' : '[';
      // Bars of `|x~|n` still open inside this bracket are left for the parser to report.
      while (!stack.empty() && stack.back().c == '|') stack.pop_back();
      if (stack.empty()) {
        sink.Error(line.ByteRange(col, col + 1), std::string("unbalanced '") + c + "': no '" + want + "' is open here");
        return false;
      }
      if (stack.back().c != want) {
        const char close = stack.back().c == '(' ? ')' : ']';
        sink.Error(line.ByteRange(col, col + 1), std::string("expected '") + close + "' to close the '" +
                                                     stack.back().c + "' at column " +
                                                     std::to_string(stack.back().column + 1) + ", found '" + c + "'");
        return false;
      }
      stack.pop_back();
      expect_term = false;
    } else if (c == '|') {
      if (i + 1 < length && s[i + 1] == '|') {
        ++i;
        expect_term = true;
        continue;
      }
      size_t j = i + 1;
      while (j < length && (s[j] == ' ' || s[j] == '\t')) ++j;
      if (!stack.empty() && stack.back().c == '|' && j < length && s[j] >= '0' && s[j] <= '9') {
        stack.pop_back();
        expect_term = false;
      } else {
        expect_term = true;
      }
    } else if (c == '.' || c == '=') {
      expect_term = true;
    } else {
      expect_term = false;
    }
  }
  for (const Open& open : stack) {
    if (open.c == '|') continue;
    const char close = open.c == '(' ? ')' : ']';
    sink.Error(line.ByteRange(open.column, open.column + 1),
               std::string("expected '") + close + "' to close this '" + open.c + "', found end of line");
    return false;
  }
  return true;
}

/// A line that failed still defines its name when it starts `name =`: the root stays the root and
/// a later definition of the same name is still a duplicate.
void KeepBrokenFormula(const LineText& line, LivenessAst& ast) {
  const std::string& s = line.text;
  size_t i = s.find_first_not_of(" \t");
  if (i == std::string::npos || !(std::isalpha(static_cast<unsigned char>(s[i])) || s[i] == '_')) return;
  const size_t begin = i;
  while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) ++i;
  const size_t end = i;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  if (i >= s.size() || s[i] != '=') return;
  Formula f;
  f.name = s.substr(begin, end - begin);
  f.name_range = line.ByteRange(static_cast<int>(begin), static_cast<int>(end));
  f.range = line.ByteRange(static_cast<int>(begin), static_cast<int>(s.size()));
  ast.formulas.push_back(std::move(f));
}

void ParseLine(LineText& line, LivenessAst& ast, DiagnosticSink& sink) {
  const int bad = FirstInvalidUtf8Byte(line.text);
  if (bad >= 0) {
    sink.Error(line.ByteRange(bad, bad + 1),
               "invalid UTF-8: " + DescribeCharacter(line.text.substr(static_cast<size_t>(bad), 1)));
    KeepBrokenFormula(line, ast);
    return;
  }
  const size_t hash = line.text.find('#');
  const size_t code_length = hash == std::string::npos ? line.text.size() : hash;
  if (hash != std::string::npos) {
    ast.comments.push_back(LiveComment{line.number, static_cast<int>(hash) + 1, line.text.substr(hash)});
  }
  if (line.text.find_first_not_of(" \t", 0) >= code_length) return;  // blank or comment-only
  line.byte_of_code_point = CodePointOffsets(line.text);
  if (!CheckBrackets(line, code_length, sink)) return KeepBrokenFormula(line, ast);

  std::optional<LineError> error;
  antlr4::ANTLRInputStream input(line.text);
  LivenessLexer lexer(&input);
  LexerErrors lexer_errors(line, error);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&lexer_errors);
  antlr4::CommonTokenStream tokens(&lexer);
  LivenessParser parser(&tokens);
  parser.removeErrorListeners();
  parser.setErrorHandler(std::make_shared<ParserErrors>(line, error));
  LivenessParser::LineContext* tree = parser.line();
  if (error) {
    sink.Error(error->range, error->message);
    return KeepBrokenFormula(line, ast);
  }
  LivenessParser::FormulaContext* f = tree->formula();
  if (f == nullptr) return;
  Formula formula;
  formula.name = f->NAME()->getText();
  const antlr4::Token* name = f->NAME()->getSymbol();
  formula.name_range = line.Range(name->getStartIndex(), name->getStopIndex() + 1);
  formula.range = line.Range(f->getStart()->getStartIndex(), f->getStop()->getStopIndex() + 1);
  if (f->expression() == nullptr) {
    const antlr4::Token* eq = f->getStop();
    sink.Error(line.Range(eq->getStopIndex() + 1, eq->getStopIndex() + 1),
               "expected a right-hand side for formula '" + formula.name + "', found end of line");
  } else {
    Transformer transformer(line, sink);
    formula.has_rhs = transformer.Expression(f->expression(), formula.rhs);
  }
  ast.formulas.push_back(std::move(formula));
}

}  // namespace

LivenessAst ParseLiveness(const std::string& text, const std::string& file, DiagnosticSink& sink) {
  LivenessAst ast;
  ast.file = file;
  const int errors_before = sink.error_count();
  size_t start = 0;
  int number = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    LineText line;
    line.file = file;
    line.number = ++number;
    line.text = text.substr(start, end - start);
    if (!line.text.empty() && line.text.back() == '\r') line.text.pop_back();
    ParseLine(line, ast, sink);
    start = end + 1;
  }
  // A file whose every line failed has nothing more to check ("no formula" would only repeat it).
  if (!ast.formulas.empty() || sink.error_count() == errors_before) CheckLiveness(ast, sink);
  return ast;
}

}  // namespace kse
