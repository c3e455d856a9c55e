#pragma once
// A value a scene gives as a number or as an expression of x, y, z and t in muParser's syntax
// (+ − * / ^, sin, cos, exp, sqrt, abs, min, max, comparisons, c ? a : b; the constant pi): a
// parabolic inflow "6*y*(1-y)", a Couette start "y". The expression is parsed when it is read,
// so that a mistake stops the scene before the run with the file, line and key.
#include <memory>
#include <string>

namespace dfsi::scene {

class Expression {
 public:
  Expression(double value = 0);  // a constant (implicit: a number is an expression)
  // `where` names the value for a message ("scene.toml:12: [boundary.x_low] velocity[0]").
  static Expression parse(const std::string& text, const std::string& where);

  bool is_constant() const { return !parser_; }
  const std::string& text() const { return text_; }
  // The value at (x, y, z) and time t; refused by name if it is not a finite number there.
  double operator()(double x, double y, double z, double t) const;

 private:
  struct Parser;                    // muParser's, with the variables it reads
  std::shared_ptr<Parser> parser_;  // shared by copies (a scene's run is serial)
  double value_ = 0;
  std::string text_, where_;
};

}  // namespace dfsi::scene
