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
    case Type::NumArray: return "num[]";
    case Type::Vec2Array: return "vec2[]";
    case Type::Vec3Array: return "vec3[]";
    case Type::Vec4Array: return "vec4[]";
    case Type::ShapeArray: return "shape[]";
  }
  return "<error>";
}

bool is_array(Type t) { return element_type(t) != Type::Error; }

Type array_of(Type element) {
  switch (element) {
    case Type::Num: return Type::NumArray;
    case Type::Vec2: return Type::Vec2Array;
    case Type::Vec3: return Type::Vec3Array;
    case Type::Vec4: return Type::Vec4Array;
    case Type::Shape: return Type::ShapeArray;
    case Type::Error: case Type::Bool: case Type::Material: case Type::NumArray: case Type::Vec2Array:
    case Type::Vec3Array: case Type::Vec4Array: case Type::ShapeArray:
      return Type::Error;
  }
  return Type::Error;
}

Type element_type(Type array) {
  switch (array) {
    case Type::NumArray: return Type::Num;
    case Type::Vec2Array: return Type::Vec2;
    case Type::Vec3Array: return Type::Vec3;
    case Type::Vec4Array: return Type::Vec4;
    case Type::ShapeArray: return Type::Shape;
    case Type::Error: case Type::Bool: case Type::Num: case Type::Vec2: case Type::Vec3: case Type::Vec4:
    case Type::Shape: case Type::Material:
      return Type::Error;
  }
  return Type::Error;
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
    case BinaryOp::Xor: return "xor";
    case BinaryOp::Union: return "|";
    case BinaryOp::Intersect: return "&";
    case BinaryOp::Difference: return "\\";
  }
  return "?";
}

}  // namespace csg::fe
