// ParseTransExpr: runs the generated ANTLR parser and turns its tree into kse::TransExpr at once.
#include "parse/trans_expr_parser.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>

#include "TransExprLexer.h"
#include "TransExprParser.h"
#include "antlr4-runtime.h"
#include "parse/utf8.h"

namespace kse {
namespace {

using kse_grammar::TransExprLexer;
using kse_grammar::TransExprParser;

/// Maps positions inside the expression text back to the file it was read from.
class PositionMap {
 public:
  explicit PositionMap(const SourceRange& start) : start_(start) {}

  // `line` is ANTLR's 1-based line, `column` its 0-based position in that line.
  SourceLocation At(size_t line, size_t column) const {
    return SourceLocation{start_.begin.line + static_cast<int>(line) - 1,
                          start_.begin.column + static_cast<int>(column)};
  }
  SourceRange Token(antlr4::Token* token) const {
    SourceRange r{start_.file, At(token->getLine(), token->getCharPositionInLine()), {}};
    const size_t length = token->getType() == antlr4::Token::EOF ? 0 : token->getText().size();
    r.end = At(token->getLine(), token->getCharPositionInLine() + length);
    return r;
  }
  SourceRange Span(antlr4::ParserRuleContext* ctx) const {
    SourceRange r = Token(ctx->getStart());
    antlr4::Token* stop = ctx->getStop();
    if (stop != nullptr && stop->getTokenIndex() >= ctx->getStart()->getTokenIndex()) r.end = Token(stop).end;
    return r;
  }
  const std::string& file() const { return start_.file; }

 private:
  SourceRange start_;
};

std::string Describe(antlr4::Token* token) {
  if (token == nullptr || token->getType() == antlr4::Token::EOF) return "end of expression";
  return "'" + token->getText() + "'";
}

/// Replaces ANTLR's console output with one kse diagnostic: the first error only, so one typo
/// does not cascade into several messages.
class ErrorListener : public antlr4::BaseErrorListener {
 public:
  ErrorListener(const PositionMap& map, DiagnosticSink& sink) : map_(map), sink_(sink) {}

  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, size_t line, size_t column,
                   const std::string& message, std::exception_ptr /*e*/) override {
    if (failed_) return;
    failed_ = true;
    SourceRange where{map_.file(), map_.At(line, column), map_.At(line, column + 1)};
    std::string text;
    if (offending == nullptr) {
      // Lexer: "token recognition error at: 'x'".
      const std::string::size_type colon = message.find(": ");
      text = "unexpected character " + (colon == std::string::npos ? message : message.substr(colon + 2));
    } else {
      where = map_.Token(offending);
      text = "unexpected " + Describe(offending);
      if (auto* parser = dynamic_cast<antlr4::Parser*>(recognizer)) text += Expected(*parser);
    }
    sink_.Error(where, "syntax error in transition expression: " + text);
  }

  bool failed() const { return failed_; }

 private:
  static std::string Expected(antlr4::Parser& parser) {
    const antlr4::misc::IntervalSet expected = parser.getExpectedTokens();
    if (expected.size() == 0 || expected.size() > 4) return "";
    std::string out;
    const std::vector<ssize_t> tokens = expected.toList();
    for (size_t i = 0; i < tokens.size(); ++i) {
      if (i > 0) out += i + 1 == tokens.size() ? " or " : ", ";
      out += TokenName(parser.getVocabulary(), tokens[i]);
    }
    return "; expected " + out;
  }
  static std::string TokenName(const antlr4::dfa::Vocabulary& vocabulary, ssize_t type) {
    if (type == static_cast<ssize_t>(antlr4::Token::EOF)) return "end of expression";
    const std::string literal = vocabulary.getLiteralName(static_cast<size_t>(type));
    if (!literal.empty()) return literal;
    const std::string symbol = vocabulary.getSymbolicName(static_cast<size_t>(type));
    if (symbol == "NAME") return "a name";
    if (symbol == "INT") return "an integer";
    if (symbol == "DOUBLE") return "a number";
    if (symbol == "STRING") return "a string";
    return symbol;
  }

  const PositionMap& map_;
  DiagnosticSink& sink_;
  bool failed_ = false;
};

/// Turns the ANTLR tree into the kse AST; reports the few errors the grammar cannot express.
class Builder {
 public:
  Builder(const PositionMap& map, DiagnosticSink& sink) : map_(map), sink_(sink) {}

  TransExpr Build(TransExprParser::TransExprContext* ctx) {
    TransExpr result;
    result.range = map_.Span(ctx);
    if (ctx->trigger() != nullptr) result.event = Trigger(ctx->trigger());
    if (ctx->condition() != nullptr) result.guard = Value(ctx->condition()->expr());
    if (ctx->actions() != nullptr) {
      for (TransExprParser::ActionContext* a : ctx->actions()->action()) result.actions.push_back(ActionOf(a));
    }
    return result;
  }

  bool ok() const { return ok_; }

 private:
  EventTrigger Trigger(TransExprParser::TriggerContext* ctx) {
    EventTrigger t;
    t.name = ctx->NAME()->getText();
    t.range = map_.Span(ctx);
    if (ctx->LPAREN() != nullptr) {
      t.is_message = true;
      for (TransExprParser::MessageArgContext* arg : ctx->messageArg()) t.arguments.push_back(arg->getText());
      if (t.arguments.size() != 3) {
        Fail(t.range, "message '" + t.name + "' takes 3 arguments (sender, receiver, content), found " +
                          std::to_string(t.arguments.size()));
      }
    }
    return t;
  }

  Expr Value(TransExprParser::ExprContext* ctx) {
    if (auto* paren = dynamic_cast<TransExprParser::ParenExprContext*>(ctx)) return Value(paren->expr());
    Expr e;
    e.range = map_.Span(ctx);
    if (auto* unary = dynamic_cast<TransExprParser::UnaryExprContext*>(ctx)) {
      e.kind = Expr::Kind::kUnary;
      e.op = unary->op->getText();
      e.operands.push_back(Value(unary->expr()));
    } else if (auto* binary = dynamic_cast<TransExprParser::BinaryExprContext*>(ctx)) {
      e.kind = Expr::Kind::kBinary;
      e.op = binary->op->getText();
      e.operands.push_back(Value(binary->expr(0)));
      e.operands.push_back(Value(binary->expr(1)));
    } else if (auto* call = dynamic_cast<TransExprParser::CallExprContext*>(ctx)) {
      return Call(call->call());
    } else if (auto* name = dynamic_cast<TransExprParser::NameExprContext*>(ctx)) {
      e.kind = Expr::Kind::kName;
      e.path = Path(name->path());
    } else if (auto* literal = dynamic_cast<TransExprParser::LiteralExprContext*>(ctx)) {
      return Literal(literal->literal());
    }
    return e;
  }

  Expr Call(TransExprParser::CallContext* ctx) {
    Expr e;
    e.kind = Expr::Kind::kCall;
    e.range = map_.Span(ctx);
    e.path = Path(ctx->path());
    for (TransExprParser::ExprContext* arg : ctx->expr()) e.operands.push_back(Value(arg));
    return e;
  }

  Expr Literal(TransExprParser::LiteralContext* ctx) {
    Expr e;
    e.range = map_.Span(ctx);
    e.text = ctx->getText();
    if (ctx->TRUE() != nullptr || ctx->FALSE() != nullptr) {
      e.kind = Expr::Kind::kBool;
    } else if (ctx->INT() != nullptr) {
      e.kind = Expr::Kind::kInt;
      errno = 0;
      std::strtoll(e.text.c_str(), nullptr, 10);
      if (errno == ERANGE) Fail(e.range, "integer literal '" + e.text + "' is out of range");
    } else if (ctx->DOUBLE() != nullptr) {
      e.kind = Expr::Kind::kDouble;
      errno = 0;
      std::strtod(e.text.c_str(), nullptr);
      if (errno == ERANGE) Fail(e.range, "number '" + e.text + "' is out of range");
    } else {
      e.kind = Expr::Kind::kString;
      e.text = Unescape(e.text.substr(1, e.text.size() - 2), e.range);
    }
    return e;
  }

  std::string Unescape(const std::string& raw, const SourceRange& where) {
    std::string out;
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '\\') {
        out += raw[i];
        continue;
      }
      const char c = raw[++i];
      switch (c) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        default: Fail(where, std::string("unknown escape '\\") + c + "' in string; use \\n, \\t, \\\" or \\\\");
      }
    }
    return out;
  }

  std::vector<std::string> Path(TransExprParser::PathContext* ctx) {
    std::vector<std::string> path;
    for (antlr4::tree::TerminalNode* name : ctx->NAME()) path.push_back(name->getText());
    return path;
  }

  Action ActionOf(TransExprParser::ActionContext* ctx) {
    Action a;
    a.range = map_.Span(ctx);
    if (auto* timeout = dynamic_cast<TransExprParser::TimeoutActionContext*>(ctx)) {
      a.kind = Action::Kind::kTimeout;
      a.timer = timeout->NAME()->getText();
      const std::string ms = timeout->INT()->getText();
      errno = 0;
      const long long value = std::strtoll(ms.c_str(), nullptr, 10);
      if (errno == ERANGE || value > kMaxTimeoutMs) {
        Fail(map_.Token(timeout->INT()->getSymbol()),
             "timer duration " + ms + " ms is out of range (at most " + std::to_string(kMaxTimeoutMs) + ")");
      } else {
        a.milliseconds = value;
      }
    } else if (auto* raise = dynamic_cast<TransExprParser::RaiseActionContext*>(ctx)) {
      a.kind = Action::Kind::kRaise;
      a.event = raise->NAME()->getText();
    } else if (auto* send = dynamic_cast<TransExprParser::SendActionContext*>(ctx)) {
      a.kind = Action::Kind::kSend;
      a.event = send->NAME()->getText();
      for (TransExprParser::MessageArgContext* arg : send->messageArg()) a.arguments.push_back(arg->getText());
    } else if (auto* assign = dynamic_cast<TransExprParser::AssignActionContext*>(ctx)) {
      a.kind = Action::Kind::kAssign;
      a.op = assign->op->getText();
      a.target.kind = Expr::Kind::kName;
      a.target.path = Path(assign->path());
      a.target.range = map_.Span(assign->path());
      a.value = Value(assign->expr());
    } else if (auto* call = dynamic_cast<TransExprParser::CallActionContext*>(ctx)) {
      a.kind = Action::Kind::kCall;
      a.value = Call(call->call());
    }
    return a;
  }

  void Fail(const SourceRange& where, std::string message) {
    sink_.Error(where, std::move(message));
    ok_ = false;
  }

  const PositionMap& map_;
  DiagnosticSink& sink_;
  bool ok_ = true;
};

// Bounds that keep the recursive-descent parser's stack small on hostile input.
constexpr size_t kMaxLength = 8192;
constexpr int kMaxNesting = 64;
constexpr int kMaxUnary = 256;

bool WithinLimits(std::string_view text, const SourceRange& start, DiagnosticSink& sink) {
  // ANTLR's input stream throws std::range_error on invalid UTF-8: report it before ANTLR sees it.
  const int bad = FirstInvalidUtf8Byte(std::string(text));
  if (bad >= 0) {
    const std::string_view before = text.substr(0, static_cast<size_t>(bad));
    const size_t newline = before.rfind('\n');
    const int lines = static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    SourceRange at = start;
    at.begin.line += lines;
    at.begin.column = (newline == std::string_view::npos ? start.begin.column + bad : bad - static_cast<int>(newline));
    at.end = {at.begin.line, at.begin.column + 1};
    sink.Error(at, "invalid UTF-8 in transition expression: " + DescribeCharacter(std::string(1, text[static_cast<size_t>(bad)])));
    return false;
  }
  if (text.size() > kMaxLength) {
    sink.Error(start, "transition expression is too long (" + std::to_string(text.size()) + " characters, at most " +
                          std::to_string(kMaxLength) + ")");
    return false;
  }
  int depth = 0;
  int unary = 0;
  for (char c : text) {
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (c == '!' || c == '-') ++unary;
    if (depth > kMaxNesting || unary > kMaxUnary) {
      sink.Error(start, "transition expression is nested too deeply (at most " + std::to_string(kMaxNesting) +
                            " parentheses and " + std::to_string(kMaxUnary) + " unary operators)");
      return false;
    }
  }
  return true;
}

}  // namespace

std::optional<TransExpr> ParseTransExpr(std::string_view text, const SourceRange& start, DiagnosticSink& sink) {
  if (!WithinLimits(text, start, sink)) return std::nullopt;
  const PositionMap map(start);
  antlr4::ANTLRInputStream input(text.data(), text.size());
  TransExprLexer lexer(&input);
  ErrorListener listener(map, sink);
  lexer.removeErrorListeners();
  lexer.addErrorListener(&listener);
  antlr4::CommonTokenStream tokens(&lexer);
  TransExprParser parser(&tokens);
  parser.removeErrorListeners();
  parser.addErrorListener(&listener);
  TransExprParser::TransExprContext* tree = parser.transExpr();
  if (listener.failed()) return std::nullopt;
  Builder builder(map, sink);
  TransExpr result = builder.Build(tree);
  if (!builder.ok()) return std::nullopt;
  return result;
}

}  // namespace kse
