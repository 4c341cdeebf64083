#include "compiler/frontend/ast.hpp"

namespace csg::fe {

const char* type_name(Type t) {
  switch (t) {
    case Type::Error: return "<error>";
    case Type::Num: return "num";
    case Type::Bool: return "bool";
    case Type::Vec2: return "vec2";
    case Type::Vec3: return "vec3";
    case Type::Vec4: return "vec4";
    case Type::Shape: return "shape";
    case Type::Material: return "material";
  }
  return "<error>";
}

const char* unary_op_spelling(UnaryOp op) {
  switch (op) {
    case UnaryOp::Neg: return "-";
    case UnaryOp::Not: return "not";
  }
  return "?";
}

const char* binary_op_spelling(BinaryOp op) {
  switch (op) {
    case BinaryOp::Add: return "+";
    case BinaryOp::Sub: return "-";
    case BinaryOp::Mul: return "*";
    case BinaryOp::Div: return "/";
    case BinaryOp::Pow: return "^";
    case BinaryOp::Lt: return "<";
    case BinaryOp::Le: return "<=";
    case BinaryOp::Gt: return ">";
    case BinaryOp::Ge: return ">=";
    case BinaryOp::Eq: return "==";
    case BinaryOp::Ne: return "!=";
    case BinaryOp::In: return "in";
    case BinaryOp::And: return "and";
    case BinaryOp::Or: return "or";
    case BinaryOp::Union: return "|";
    case BinaryOp::Intersect: return "&";
    case BinaryOp::Difference: return "\\";
  }
  return "?";
}

}  // namespace csg::fe
