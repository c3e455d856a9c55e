#include "dfsi/scene/expression.hpp"

#include <cmath>

#include <fmt/format.h>
#include <muParser.h>

#include "dfsi/core/error.hpp"

namespace dfsi::scene {

struct Expression::Parser {
  mu::Parser parser;
  double x = 0, y = 0, z = 0, t = 0;
};

Expression::Expression(double value) : value_(value), text_(fmt::format("{}", value)) {}

Expression Expression::parse(const std::string& text, const std::string& where) {
  Expression e;
  e.text_ = text;
  e.where_ = where;
  auto p = std::make_shared<Parser>();
  try {
    p->parser.DefineVar("x", &p->x);
    p->parser.DefineVar("y", &p->y);
    p->parser.DefineVar("z", &p->z);
    p->parser.DefineVar("t", &p->t);
    p->parser.DefineConst("pi", M_PI);
    p->parser.SetExpr(text);
    p->parser.Eval();  // parses it now
  } catch (const mu::Parser::exception_type& error) {
    fail("{}: '{}' is not an expression of x, y, z and t: {}", where, text, error.GetMsg());
  }
  e.parser_ = std::move(p);
  return e;
}

double Expression::operator()(double x, double y, double z, double t) const {
  if (!parser_) return value_;
  parser_->x = x;
  parser_->y = y;
  parser_->z = z;
  parser_->t = t;
  double v = 0;
  try {
    v = parser_->parser.Eval();
  } catch (const mu::Parser::exception_type& error) {
    fail("{}: '{}' at (x, y, z, t) = ({:g}, {:g}, {:g}, {:g}): {}", where_, text_, x, y, z, t, error.GetMsg());
  }
  if (!std::isfinite(v)) fail("{}: '{}' is {} at (x, y, z, t) = ({:g}, {:g}, {:g}, {:g})", where_, text_, v, x, y, z, t);
  return v;
}

}  // namespace dfsi::scene
