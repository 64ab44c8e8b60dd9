// prepare_stroke.cpp — pv::prepare_stroke and pv::make_stroke (tool_executer.h): the host side of
// pv_stroke_prepare, shared by the Tool Executer and the CPU reference.
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

#include "polyvox/core/finite.h"
#include "polyvox/gpu/swept_tip.h"
#include "polyvox/yggdrasil/tool_executer.h"

namespace pv {
namespace {

// "(1, 2, nan)": the first `n` components of v.
std::string components(const float* v, int n) {
    std::ostringstream out;
    out << '(';
    for (int k = 0; k < n; ++k) out << (k ? ", " : "") << v[k];
    out << ')';
    return out.str();
}

// The message for PV_STROKE_NOT_FINITE: names the first field pv_stroke_prepare rejected.
std::string not_finite_message(const pv_stroke& s) {
    struct Field {
        const char* name;
        const float* v;
        int shown;  // components that mean something (p0, p1, extent: xyz)
    };
    const float q[4] = {s.orientation.x, s.orientation.y, s.orientation.z, s.orientation.w};
    for (const Field& f : {Field{"p0", s.p0, 3}, Field{"p1", s.p1, 3}, Field{"extent", s.extent, 3},
                           Field{"orientation quaternion (x, y, z, w)", q, 4}, Field{"colour", s.colour, 4},
                           Field{"params", s.params, 4}}) {
        if (pv::finite(f.v, 4)) continue;
        // An unused w component that is not finite is shown too, so the message explains itself.
        const int n = pv::finite(f.v, f.shown) ? 4 : f.shown;
        return std::string("stroke ") + f.name + " is not finite " + components(f.v, n);
    }
    std::ostringstream out;
    if (!std::isfinite(s.weight))
        out << "stroke weight is not finite (" << s.weight << ")";
    else
        out << "stroke speed is not finite (" << s.speed << ")";
    return out.str();
}

}  // namespace

void prepare_stroke(pv_stroke& stroke, WeightMode mode) {
    const int result = pv_stroke_prepare(&stroke, mode == WeightMode::kScalesTip ? 1 : 0);
    std::ostringstream out;
    switch (result) {
        case PV_STROKE_OK:
            return;
        case PV_STROKE_NOT_FINITE:
            throw StrokeError(not_finite_message(stroke));
        case PV_STROKE_BAD_EXTENT:
            out << "stroke extent must be > 0 (got " << stroke.extent[0] << ", " << stroke.extent[1] << ", "
                << stroke.extent[2] << ")";
            break;
        case PV_STROKE_BAD_QUATERNION: {
            const pv_quat& o = stroke.orientation;
            const float q[4] = {o.x, o.y, o.z, o.w};
            const float length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            out << "stroke orientation quaternion (x, y, z, w) " << components(q, 4)
                << " is not near unit length (length " << length << ", must be within 0.5..2)";
            break;
        }
        case PV_STROKE_BAD_SHAPE:
            out << "stroke shape " << stroke.shape << " is neither PV_TIP_ELLIPSOID (" << PV_TIP_ELLIPSOID
                << ") nor PV_TIP_BOX (" << PV_TIP_BOX << ")";
            break;
        case PV_STROKE_BAD_DEPTH:
            out << "stroke depth " << stroke.depth << " is outside " << PV_MIN_DEPTH << ".." << PV_MAX_DEPTH;
            break;
        default:
            out << "pv_stroke_prepare refused the stroke with unknown code " << result;
            break;
    }
    throw StrokeError(out.str());
}

pv_stroke make_stroke(float x0, float y0, float z0, float x1, float y1, float z1, float diameter) {
    pv_stroke s{};
    s.p0[0] = x0;
    s.p0[1] = y0;
    s.p0[2] = z0;
    s.p1[0] = x1;
    s.p1[1] = y1;
    s.p1[2] = z1;
    for (int k = 0; k < 3; ++k) s.extent[k] = diameter;
    s.orientation = pv_quat{0.0f, 0.0f, 0.0f, 1.0f};
    for (float& c : s.colour) c = 1.0f;
    s.weight = 1.0f;
    s.speed = 0.0f;
    s.phase = PV_PHASE_MIDDLE;
    s.shape = PV_TIP_ELLIPSOID;
    return s;
}

}  // namespace pv
