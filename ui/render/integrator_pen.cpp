#include "render/integrator_pen.h"

namespace fieldlab {

namespace {

QColor validColor(const std::string &hex)
{
    const QColor c(QString::fromStdString(hex));
    return c.isValid() ? c : QColor(Qt::black);
}

} // namespace

QColor integratorColor(const std::vector<IntegratorDef> &integrators, std::size_t index)
{
    return validColor(integratorStyle(integrators, index).color);
}

QColor methodQColor(std::string_view method) { return validColor(methodColor(method)); }

QVector<qreal> variantDashes(int variant)
{
    // Patterns far apart, so a second and third row of one method stay apart at a glance.
    static const QVector<QVector<qreal>> patterns = {{4, 2.5}, {1, 2}, {5, 2, 1, 2}, {8, 3}};
    if (variant <= 0)
        return {};
    return patterns[(variant - 1) % patterns.size()];
}

QPen integratorPen(const std::vector<IntegratorDef> &integrators, std::size_t index, double width)
{
    const IntegratorStyle style = integratorStyle(integrators, index);
    QPen pen(validColor(style.color), width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    if (style.variant > 0) {
        pen.setCapStyle(Qt::FlatCap);
        pen.setDashPattern(variantDashes(style.variant));
    }
    return pen;
}

} // namespace fieldlab
