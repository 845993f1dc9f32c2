#include "render/scene_export.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>

namespace fieldlab {

bool exportPicture(const RenderInput &input, const RenderStyle &style, const QString &fileName, const QSize &size,
                   QString *error)
{
    const SceneRenderer renderer(style);
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    auto fail = [&](const QString &why) {
        if (error != nullptr)
            *error = fileName + QStringLiteral(": ") + why;
        return false;
    };
    if (size.width() < 16 || size.height() < 16 || size.width() > 16384 || size.height() > 16384)
        return fail(QCoreApplication::translate("SceneExport", "size %1×%2 is outside 16…16384 pixels").arg(size.width()).arg(size.height()));
    if (suffix == QLatin1String("png")) {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter painter(&image);
        renderer.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), input);
        painter.end();
        if (!image.save(fileName, "PNG"))
            return fail(QCoreApplication::translate("SceneExport", "cannot write the PNG (missing folder or no permission)"));
        return true;
    }
    if (suffix == QLatin1String("svg")) {
        QSvgGenerator generator;
        generator.setFileName(fileName);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(input.scene ? QString::fromStdString(input.scene->title) : QString());
        generator.setDescription(QStringLiteral("FieldLab"));
        QPainter painter;
        if (!painter.begin(&generator))
            return fail(QCoreApplication::translate("SceneExport", "cannot write the SVG (missing folder or no permission)"));
        renderer.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), input);
        painter.end();
        return true;
    }
    if (suffix == QLatin1String("pdf")) {
        QPdfWriter writer(fileName);
        writer.setResolution(96);
        writer.setPageSize(QPageSize(QSizeF(size) * (25.4 / 96.0), QPageSize::Millimeter));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setTitle(input.scene ? QString::fromStdString(input.scene->title) : QString());
        writer.setCreator(QStringLiteral("FieldLab"));
        QPainter painter;
        if (!painter.begin(&writer))
            return fail(QCoreApplication::translate("SceneExport", "cannot write the PDF (missing folder or no permission)"));
        renderer.paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), input);
        painter.end();
        return true;
    }
    return fail(QCoreApplication::translate("SceneExport", "unknown picture format '.%1' (png, svg or pdf)").arg(suffix));
}

} // namespace fieldlab
