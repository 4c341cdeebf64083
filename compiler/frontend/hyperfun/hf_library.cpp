// HyperFun's built-in math and its FRep library, mapped onto csgc's
// built-ins and stdlib (docs/hyperfun.md has the table). Library values are
// minus the stdlib shape sampled at the call's point array: HyperFun is
// f >= 0 inside.
#include "compiler/frontend/hyperfun/hf_translator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

namespace csg::fe::hf {
namespace {

struct Unary {
  const char* csgc;
  double (*fn)(double);
};
const std::map<std::string, Unary>& unary_builtins() {
  static const std::map<std::string, Unary> kUnary = {
      {"sqrt", {"sqrt", [](double v) { return std::sqrt(v); }}},
      {"exp", {"exp", [](double v) { return std::exp(v); }}},
      {"log", {"log", [](double v) { return std::log(v); }}},
      {"logd", {"log10", [](double v) { return std::log10(v); }}},
      {"sin", {"sin", [](double v) { return std::sin(v); }}},
      {"cos", {"cos", [](double v) { return std::cos(v); }}},
      {"tan", {"tan", [](double v) { return std::tan(v); }}},
      {"asin", {"asin", [](double v) { return std::asin(v); }}},
      {"acos", {"acos", [](double v) { return std::acos(v); }}},
      {"atan", {"atan", [](double v) { return std::atan(v); }}},
      {"abs", {"abs", [](double v) { return std::fabs(v); }}},
      {"sinh", {"sinh", [](double v) { return std::sinh(v); }}},
      {"cosh", {"cosh", [](double v) { return std::cosh(v); }}},
      {"tanh", {"tanh", [](double v) { return std::tanh(v); }}},
      {"ceil", {"ceil", [](double v) { return std::ceil(v); }}},
      {"floor", {"floor", [](double v) { return std::floor(v); }}},
      {"int", {"trunc", [](double v) { return std::trunc(v); }}},
  };
  return kUnary;
}

// Names hfp knows that csgc does not read, with why.
const char* unsupported_reason(const std::string& name) {
  static const std::map<std::string, const char*> kWhy = {
      {"hfr", "hfR reads an R-function data file"},
      {"hfvoxel", "hfVoxel reads voxel data files"},
      {"hfbeziervolume", "hfBezierVolume reads control-point data"},
      {"hfbsplinevolume", "hfBSplineVolume reads control-point data"},
      {"hfbezierpatch", "hfBezierPatch reads control-point data"},
      {"hfcubicbspline", "hfCubicBSpline reads control-point data"},
  };
  auto it = kWhy.find(name);
  return it == kWhy.end() ? nullptr : it->second;
}

}  // namespace

Val Translator::builtin(const HfExpr& e, bool* found) {
  *found = true;
  Span s = e.span;
  auto arity = [&](std::size_t n) {
    if (e.args.size() != n)
      error(DiagKind::ArityMismatch, e.span,
            "'" + e.name + "' takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s") + ", got " +
                std::to_string(e.args.size()));
  };
  auto args_of = [&](std::initializer_list<const Val*> vs) {
    std::vector<ExprPtr> a;
    for (const Val* v : vs) a.push_back(ref(*v, s));
    return a;
  };
  if (auto it = unary_builtins().find(e.name); it != unary_builtins().end()) {
    arity(1);
    Val v = number(*e.args[0]);
    std::optional<double> k;
    if (v.known) k = it->second.fn(*v.known);
    return bind(call(it->second.csgc, args_of({&v}), s), k, s);
  }
  if (e.name == "sign") {
    // hfp's sign: -1 below 0, else 1 (sign(0) = 1).
    arity(1);
    Val v = number(*e.args[0]);
    std::optional<double> k;
    if (v.known) k = *v.known < 0 ? -1 : 1;
    return bind(std::make_unique<IfExpr>(s, binary(BinaryOp::Lt, ref(v, s), literal(0, s), s), literal(-1, s),
                                         literal(1, s)),
                k, s);
  }
  if (e.name == "frac") {
    // modf's fraction: x - trunc(x), with the sign of x.
    arity(1);
    Val v = number(*e.args[0]);
    std::optional<double> k;
    if (v.known) k = *v.known - std::trunc(*v.known);
    return bind(binary(BinaryOp::Sub, ref(v, s), call("trunc", args_of({&v}), s), s), k, s);
  }
  if (e.name == "mod") {
    // hfp: fmod(round(a), round(b)), rounding halves up: the remainder of the
    // two integers, with the sign of the dividend.
    arity(2);
    Val a = number(*e.args[0]);
    Val b = number(*e.args[1]);
    auto rounded = [&](const Val& v) {
      std::optional<double> k;
      if (v.known) k = std::floor(*v.known + 0.5);
      std::vector<ExprPtr> arg;
      arg.push_back(binary(BinaryOp::Add, ref(v, s), literal(0.5, s), s));
      return bind(call("floor", std::move(arg), s), k, s);
    };
    Val ra = rounded(a), rb = rounded(b);
    std::optional<double> k;
    if (ra.known && rb.known) k = std::fmod(*ra.known, *rb.known);
    Val q = bind(call("trunc", [&] {
                   std::vector<ExprPtr> arg;
                   arg.push_back(binary(BinaryOp::Div, ref(ra, s), ref(rb, s), s));
                   return arg;
                 }(),
                      s),
                 std::nullopt, s);
    return bind(binary(BinaryOp::Sub, ref(ra, s), binary(BinaryOp::Mul, ref(rb, s), ref(q, s), s), s), k, s);
  }
  if (e.name == "max" || e.name == "min" || e.name == "atan2") {
    arity(2);
    Val a = number(*e.args[0]);
    Val b = number(*e.args[1]);
    std::optional<double> k;
    if (a.known && b.known)
      k = e.name == "max" ? std::max(*a.known, *b.known)
          : e.name == "min" ? std::min(*a.known, *b.known)
                            : std::atan2(*a.known, *b.known);
    return bind(call(e.name, args_of({&a, &b}), s), k, s);
  }
  *found = false;
  return Val{};
}

bool Translator::library_call(const HfExpr& e, Val* out) {
  Span s = e.span;
  if (const char* why = unsupported_reason(e.name))
    error(DiagKind::HyperFunUnsupported, e.name_span, std::string(why) + ": not supported by csgc's HyperFun reader");
  if (e.name.rfind("hfsardef", 0) == 0)
    error(DiagKind::HyperFunUnsupported, e.name_span,
          "hfp registers the SARDF operations as hfDUni, hfDInt and hfDSub: call those (docs/hyperfun.md)");
  if (e.name.rfind("hfa_", 0) == 0)
    error(DiagKind::HyperFunUnsupported, e.name_span,
          "HyperFun attribute functions (hfA_...) are not supported by csgc's HyperFun reader");

  auto arity = [&](std::size_t n) {
    if (e.args.size() != n)
      error(DiagKind::ArityMismatch, e.span,
            "'" + e.name + "' takes " + std::to_string(n) + " arguments, got " + std::to_string(e.args.size()));
  };
  auto point = [&](std::size_t i) {
    std::vector<Val> q = elements(e, i, 3);
    return vec3(q[0], q[1], q[2], s);
  };
  auto vec_at = [&](const std::vector<Val>& a, std::size_t k) { return vec3(a[k], a[k + 1], a[k + 2], s); };
  auto nums = [&](std::size_t from) {
    std::vector<Val> v;
    for (std::size_t i = from; i < e.args.size(); ++i) v.push_back(number(*e.args[i]));
    return v;
  };
  auto sampled = [&](ExprPtr shape, ExprPtr q) {
    std::vector<Arg> a;
    a.push_back(Arg{std::nullopt, s, std::move(q)});
    return std::make_unique<CallExpr>(s, std::move(shape), std::move(a));
  };
  // HyperFun value of a stdlib shape fn(args) at the point array arg 0.
  auto primitive = [&](const char* fn, std::vector<ExprPtr> args) {
    ExprPtr q = point(0);
    return bind(negate(sampled(call(fn, std::move(args), s), std::move(q)), s), std::nullopt, s);
  };
  auto with_center = [&](const char* fn, std::size_t reals) {
    arity(2 + reals);
    std::vector<Val> c = elements(e, 1, 3);
    std::vector<Val> r = nums(2);
    std::vector<ExprPtr> args;
    for (const Val& v : r) args.push_back(ref(v, s));
    args.push_back(vec3(c[0], c[1], c[2], s));
    return primitive(fn, std::move(args));
  };
  // sum over terms of term(k)(q), minus T: HyperFun's soft objects and convolutions.
  auto density = [&](std::size_t n, const std::function<ExprPtr(std::size_t)>& term, const Val& T) {
    std::vector<Val> q = elements(e, 0, 3);
    Val acc = constant(0);
    for (std::size_t k = 0; k < n; ++k) {
      step(s);
      acc = bind(binary(BinaryOp::Add, ref(acc, s), sampled(term(k), vec3(q[0], q[1], q[2], s)), s), std::nullopt, s);
    }
    return bind(binary(BinaryOp::Sub, ref(acc, s), ref(T, s), s), std::nullopt, s);
  };
  // Two or three call arguments (a null b or c is left out).
  auto args3 = [&](ExprPtr a, ExprPtr b, ExprPtr c) {
    std::vector<ExprPtr> v;
    v.push_back(std::move(a));
    if (b) v.push_back(std::move(b));
    if (c) v.push_back(std::move(c));
    return v;
  };
  // conv_triangle_term over the corners starting at v[i1], v[i2], v[i3].
  auto triangle_term = [&](const std::vector<Val>& v, std::size_t i1, std::size_t i2, std::size_t i3, const Val& S) {
    std::vector<ExprPtr> a = args3(vec_at(v, i1), vec_at(v, i2), vec_at(v, i3));
    a.push_back(ref(S, s));
    return call("conv_triangle_term", std::move(a), s);
  };
  // A space map: the array arg 0 becomes the stdlib map of each coordinate field.
  auto space_map = [&](const char* fn, const std::function<std::vector<ExprPtr>()>& extra) {
    std::vector<Val> q = elements(e, 0, 3);
    static const char* kAxis[] = {"x", "y", "z"};
    std::vector<Val> mapped;
    for (std::size_t k = 0; k < 3; ++k) {
      std::vector<ExprPtr> args;
      args.push_back(std::make_unique<NameExpr>(s, kAxis[k]));
      for (ExprPtr& a : extra()) args.push_back(std::move(a));
      mapped.push_back(bind(sampled(call(fn, std::move(args), s), vec3(q[0], q[1], q[2], s)), std::nullopt, s));
    }
    for (std::size_t k = 0; k < 3; ++k) set_array(e, 0, k, mapped[k]);
    return constant(1);  // hfp's transformations return 1
  };
  auto axis_fn = [&](const std::string& base) { return base + "_" + std::string(1, e.name.back()); };

  const std::string& n = e.name;
  if (n == "hfsphere") { *out = with_center("sphere", 1); return true; }
  if (n == "hfellipsoid") { *out = with_center("ellipsoid", 3); return true; }
  if (n == "hfsuperell") { *out = with_center("superellipsoid", 5); return true; }
  if (n == "hfcylinderx" || n == "hfcylindery" || n == "hfcylinderz") {
    *out = with_center(axis_fn("cylinder").c_str(), 1);
    return true;
  }
  if (n == "hfellcylx" || n == "hfellcyly" || n == "hfellcylz") {
    *out = with_center(axis_fn("ellcylinder").c_str(), 2);
    return true;
  }
  if (n == "hfconex" || n == "hfconey" || n == "hfconez") {
    *out = with_center(axis_fn("cone").c_str(), 1);
    return true;
  }
  if (n == "hfellconex" || n == "hfellconey" || n == "hfellconez") {
    *out = with_center(axis_fn("ellcone").c_str(), 2);
    return true;
  }
  if (n == "hftorusx" || n == "hftorusy" || n == "hftorusz") {
    *out = with_center(axis_fn("torus").c_str(), 2);
    return true;
  }
  if (n == "hfblock") {
    arity(5);
    std::vector<Val> c = elements(e, 1, 3);
    std::vector<Val> d = nums(2);
    *out = primitive("block", args3(vec3(c[0], c[1], c[2], s), vec3(d[0], d[1], d[2], s), nullptr));
    return true;
  }
  if (n == "hfblobby" || n == "hfmetaball" || n == "hfsoft") {
    bool soft = n == "hfsoft";
    arity(soft ? 6 : 7);
    std::vector<Val> cx = elements(e, 1, 1);
    std::size_t count = cx.size();
    std::vector<Val> cy = elements(e, 2, count), cz = elements(e, 3, count);
    std::vector<Val> p1 = elements(e, 4, count);
    std::vector<Val> p2 = soft ? std::vector<Val>{} : elements(e, 5, count);
    Val T = number(*e.args[soft ? 5 : 6]);
    const char* fn = n == "hfblobby" ? "blobby_term" : n == "hfmetaball" ? "metaball_term" : "soft_term";
    *out = density(count, [&](std::size_t k) {
      return call(fn, args3(vec3(cx[k], cy[k], cz[k], s), ref(p1[k], s), soft ? nullptr : ref(p2[k], s)), s);
    }, T);
    return true;
  }
  if (n == "hfconvpoint" || n == "hfconvcurve" || n == "hfconvtriangle") {
    arity(4);
    std::vector<Val> S = elements(e, 2, 1);
    std::size_t count = S.size();
    std::size_t per = n == "hfconvpoint" ? 3 : n == "hfconvcurve" ? 3 : 9;
    std::vector<Val> v = elements(e, 1, per * count + (n == "hfconvcurve" ? 3 : 0));
    Val T = number(*e.args[3]);
    *out = density(count, [&](std::size_t k) {
      if (n == "hfconvpoint") return call("conv_point_term", args3(vec_at(v, 3 * k), ref(S[k], s), nullptr), s);
      if (n == "hfconvcurve") {
        std::vector<ExprPtr> a = args3(vec_at(v, 3 * k), vec_at(v, 3 * k + 3), ref(S[k], s));
        return call("conv_line_term", std::move(a), s);
      }
      return triangle_term(v, 9 * k, 9 * k + 3, 9 * k + 6, S[k]);
    }, T);
    return true;
  }
  if (n == "hfconvline") {
    arity(5);
    std::vector<Val> S = elements(e, 3, 1);
    std::size_t count = S.size();
    std::vector<Val> b = elements(e, 1, 3 * count), en = elements(e, 2, 3 * count);
    Val T = number(*e.args[4]);
    *out = density(count, [&](std::size_t k) {
      return call("conv_line_term", args3(vec_at(b, 3 * k), vec_at(en, 3 * k), ref(S[k], s)), s);
    }, T);
    return true;
  }
  if (n == "hfconvmesh") {
    arity(5);
    std::vector<Val> S = elements(e, 3, 1);
    std::size_t count = S.size();
    std::vector<Val> v = elements(e, 1, 3), tri = elements(e, 2, 3 * count);
    Val T = number(*e.args[4]);
    std::vector<std::size_t> corner(3 * count);
    for (std::size_t k = 0; k < 3 * count; ++k) {
      double i = tri[k].known ? std::trunc(*tri[k].known) : -1;  // hfp casts the index to int
      if (!(i >= 1 && 3 * i <= static_cast<double>(v.size())))
        error(DiagKind::IndexOutOfRange, e.args[2]->span,
              "hfConvMesh: triangle corner " + std::to_string(k + 1) + " is not a known vertex number from 1 to " +
                  std::to_string(v.size() / 3));
      corner[k] = 3 * (static_cast<std::size_t>(i) - 1);
    }
    *out = density(count, [&](std::size_t k) {
      return triangle_term(v, corner[3 * k], corner[3 * k + 1], corner[3 * k + 2], S[k]);
    }, T);
    return true;
  }
  if (n == "hfnoiseg") {
    arity(4);
    std::vector<Val> r = nums(1);
    std::vector<ExprPtr> args;
    for (const Val& v : r) args.push_back(ref(v, s));
    // gardner_noise is minus hfNoiseG, so the HyperFun value is its negation.
    *out = primitive("gardner_noise", std::move(args));
    return true;
  }
  if (n == "hfblenduni" || n == "hfblendint") {
    arity(5);
    std::vector<Val> r = nums(0);
    if (r[3].known && r[4].known && (std::fabs(*r[3].known) < kEps || std::fabs(*r[4].known) < kEps))
      error(DiagKind::InvalidRange, e.span, "'" + n + "': a1 and a2 must not be 0 (hfp rejects them too)");
    std::vector<ExprPtr> args;
    args.push_back(negate(ref(r[0], s), s));
    args.push_back(negate(ref(r[1], s), s));
    for (std::size_t k = 2; k < 5; ++k) args.push_back(ref(r[k], s));
    const char* fn = n == "hfblenduni" ? "blend_union" : "blend_intersection";
    *out = bind(negate(call(fn, std::move(args), s), s), std::nullopt, s);
    return true;
  }
  if (n == "hfscale3d" || n == "hfshift3d") {
    arity(4);
    std::vector<Val> q = elements(e, 0, 3);
    std::vector<Val> d = nums(1);
    BinaryOp op = n == "hfscale3d" ? BinaryOp::Div : BinaryOp::Sub;
    for (std::size_t k = 0; k < 3; ++k) {
      std::optional<double> kv;
      if (q[k].known && d[k].known) kv = op == BinaryOp::Div ? *q[k].known / *d[k].known : *q[k].known - *d[k].known;
      set_array(e, 0, k, bind(binary(op, ref(q[k], s), ref(d[k], s), s), kv, s));
    }
    *out = constant(1);
    return true;
  }
  if (n == "hfrotate3dx" || n == "hfrotate3dy" || n == "hfrotate3dz") {
    arity(2);
    Val a = number(*e.args[1]);
    *out = space_map(axis_fn("rotate").c_str(), [&] { return args3(ref(a, s), nullptr, nullptr); });
    return true;
  }
  if (n == "hftwistx" || n == "hftwisty" || n == "hftwistz" || n == "hftaperx" || n == "hftapery" || n == "hftaperz") {
    arity(5);
    std::vector<Val> r = nums(1);
    std::string fn = axis_fn(n.rfind("hftwist", 0) == 0 ? "twist" : "taper");
    *out = space_map(fn.c_str(), [&] {
      std::vector<ExprPtr> a;
      for (const Val& v : r) a.push_back(ref(v, s));
      return a;
    });
    return true;
  }
  if (n == "hfstretch3d") {
    arity(5);
    std::vector<Val> c = elements(e, 1, 3);
    std::vector<Val> k = nums(2);
    *out = space_map("stretch", [&] {
      return args3(vec3(c[0], c[1], c[2], s), vec3(k[0], k[1], k[2], s), nullptr);
    });
    return true;
  }
  if (n == "hfconvarc") {
    // hfConvArc(x, center, radius, theta, axis, angle, S, T): one arc per
    // element of S; theta and angle in degrees (conv_arc_term takes radians).
    arity(8);
    std::vector<Val> S = elements(e, 6, 1);
    std::size_t count = S.size();
    std::vector<Val> c = elements(e, 1, 3 * count), r = elements(e, 2, count), th = elements(e, 3, count);
    std::vector<Val> ax = elements(e, 4, 3 * count), an = elements(e, 5, count);
    Val T = number(*e.args[7]);
    auto radians = [&](const Val& deg) {
      return binary(BinaryOp::Mul, ref(deg, s), literal(3.141592653589793 / 180, s), s);
    };
    *out = density(count, [&](std::size_t k) {
      std::vector<ExprPtr> a = args3(vec_at(c, 3 * k), ref(r[k], s), radians(th[k]));
      a.push_back(vec_at(ax, 3 * k));
      a.push_back(radians(an[k]));
      a.push_back(ref(S[k], s));
      return call("conv_arc_term", std::move(a), s);
    }, T);
    return true;
  }
  if (n == "hfconvliner") {
    // hfConvLineR(x, begin, end, R): the clamped sum over the segments, minus
    // the threshold of the last one (conv_lines_r).
    arity(4);
    std::vector<Val> en = elements(e, 2, 3);
    std::size_t count = en.size() / 3;  // hfp counts the segments by the end array
    std::vector<Val> b = elements(e, 1, 3 * count);
    Val R = number(*e.args[3]);
    ExprPtr S = call("conv_line_r_width", args3(ref(R, s), nullptr, nullptr), s);
    Val width = bind(std::move(S), std::nullopt, s);
    Val dens = density(count, [&](std::size_t k) {
      return call("conv_line_term", args3(vec_at(b, 3 * k), vec_at(en, 3 * k), ref(width, s)), s);
    }, constant(0));
    std::vector<ExprPtr> len;
    len.push_back(binary(BinaryOp::Sub, vec_at(en, 3 * (count - 1)), vec_at(b, 3 * (count - 1)), s));
    std::vector<ExprPtr> level = args3(call("length", std::move(len), s), ref(R, s), nullptr);
    *out = bind(binary(BinaryOp::Sub, call("min", args3(ref(dens, s), literal(1, s), nullptr), s),
                       call("conv_line_r_level", std::move(level), s), s),
                std::nullopt, s);
    return true;
  }
  if (n == "hfspacemapexp" || n == "hfspacemapcubic") {
    // hfSpaceMapExp/Cubic(xt, source, target, b): one source/target pair per
    // three elements of source, applied to xt in turn.
    arity(4);
    std::vector<Val> from = elements(e, 1, 3);
    if (from.size() % 3 != 0)
      error(DiagKind::InvalidRange, e.args[1]->span,
            "'" + n + "': the source array holds points, 3 elements each, not " + std::to_string(from.size()));
    std::vector<Val> to = elements(e, 2, from.size()), reach = elements(e, 3, from.size());
    const char* fn = n == "hfspacemapexp" ? "space_map_exp" : "space_map_cubic";
    for (std::size_t k = 0; k < from.size(); k += 3) {
      step(s);
      *out = space_map(fn, [&] { return args3(vec_at(from, k), vec_at(to, k), vec_at(reach, k)); });
    }
    return true;
  }
  if (n == "hfduni" || n == "hfdint" || n == "hfdsub") {
    // hfDUni/hfDInt/hfDSub(f1, f2, r, alpha): minus the stdlib operation on
    // the csgc fields -f1, -f2 (sardef_max is HyperFun's uni_sardef_1).
    arity(4);
    std::vector<Val> r = nums(0);
    bool uni = n == "hfduni";
    std::vector<ExprPtr> args = args3(uni ? ref(r[0], s) : negate(ref(r[0], s), s),
                                      n == "hfdint" ? negate(ref(r[1], s), s) : ref(r[1], s), ref(r[2], s));
    args.push_back(ref(r[3], s));
    ExprPtr v = call("sardef_max", std::move(args), s);
    *out = bind(uni ? std::move(v) : negate(std::move(v), s), std::nullopt, s);
    return true;
  }
  if (n == "hfsawtooth") {
    // hfSawtooth(t, n, a, f): the same value (a wave, not a field); n bounds
    // the unrolled sum, so it must be known when the program is read.
    arity(4);
    std::vector<Val> r = nums(0);
    if (!r[1].known)
      error(DiagKind::NotConstant, e.args[1]->span, "hfSawtooth: the number of terms must be known when the program is read");
    std::vector<ExprPtr> args = args3(ref(r[0], s), literal(std::trunc(*r[1].known), s), ref(r[2], s));
    args.push_back(ref(r[3], s));
    *out = bind(call("sawtooth", std::move(args), s), std::nullopt, s);
    return true;
  }
  if (n.rfind("hf", 0) == 0 && n.size() > 2)
    error(DiagKind::HyperFunUnsupported, e.name_span,
          "'" + n + "' is not in csgc's HyperFun library mapping (docs/hyperfun.md lists what is)");
  return false;
}

}  // namespace csg::fe::hf
