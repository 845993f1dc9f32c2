#include "render/scene_export.h"
#include "render/gallery_text.h"

#include "fieldlab/output_file.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPdfWriter>
#include <QSvgGenerator>

namespace fieldlab {

QString svgMetadataText(const QString &text)
{
    // QSvgGenerator copies its title and description into the file as they are: escaped here, so
    // that "Tom & Jerry <3" or "</title><script>" stay text and the file stays XML.
    return text.toHtmlEscaped();
}

std::optional<QString> checkPictureFile(const QString &fileName, const std::vector<std::string> &inputs)
{
    // What the path is comes first: "/dev/full" is a device before it is a name without an extension.
    if (auto problem = checkOutputFile(fileName.toStdString(), inputs))
        return QString::fromStdString(*problem);
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") && suffix != QLatin1String("pdf"))
        return QCoreApplication::translate("SceneExport", "unknown picture format '.%1' (png, svg or pdf)").arg(suffix);
    return std::nullopt;
}

std::optional<QString> writePictureFile(const QString &fileName, const QByteArray &bytes)
{
    if (auto problem = writeFileAtomically(fileName.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size()))))
        return fileName + QStringLiteral(": ") +
               QCoreApplication::translate("SceneExport", "cannot write the picture: %1").arg(QString::fromStdString(*problem));
    return std::nullopt;
}

QImage paintedImage(const QSize &size, const std::function<void(QPainter &, const QRectF &)> &paint)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return image;
    image.fill(Qt::white);
    QPainter painter(&image);
    paint(painter, QRectF(QPointF(0, 0), QSizeF(size)));
    painter.end();
    return image;
}

bool exportPainting(const QString &fileName, const QSize &size, const QString &title,
                    const std::function<void(QPainter &, const QRectF &)> &paint, QString *error)
{
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    const QRectF target(QPointF(0, 0), QSizeF(size));
    auto fail = [&](const QString &why) {
        if (error != nullptr)
            *error = fileName + QStringLiteral(": ") + why;
        return false;
    };
    if (size.width() < 16 || size.height() < 16 || size.width() > 16384 || size.height() > 16384)
        return fail(QCoreApplication::translate("SceneExport", "size %1×%2 is outside 16…16384 pixels").arg(size.width()).arg(size.height()));
    if (auto problem = checkPictureFile(fileName))
        return fail(*problem);
    // The picture is made in memory and written in one piece (writePictureFile): a failed write
    // never leaves half a picture where a good file was.
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (suffix == QLatin1String("png")) {
        const QImage image = paintedImage(size, paint);
        if (image.isNull())
            return fail(QCoreApplication::translate("SceneExport", "out of memory for a %1×%2 picture").arg(size.width()).arg(size.height()));
        if (!image.save(&buffer, "PNG"))
            return fail(QCoreApplication::translate("SceneExport", "cannot encode the PNG"));
    } else if (suffix == QLatin1String("svg")) {
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(size);
        generator.setViewBox(QRect(QPoint(0, 0), size));
        generator.setTitle(svgMetadataText(title));
        generator.setDescription(QStringLiteral("FieldLab"));
        QPainter painter;
        if (!painter.begin(&generator))
            return fail(QCoreApplication::translate("SceneExport", "cannot draw the SVG"));
        paint(painter, target);
        painter.end();
    } else {
        QPdfWriter writer(&buffer);
        writer.setResolution(96);
        writer.setPageSize(QPageSize(QSizeF(size) * (25.4 / 96.0), QPageSize::Millimeter));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        writer.setTitle(title);
        writer.setCreator(QStringLiteral("FieldLab"));
        QPainter painter;
        if (!painter.begin(&writer))
            return fail(QCoreApplication::translate("SceneExport", "cannot draw the PDF"));
        paint(painter, target);
        painter.end();
    }
    buffer.close();
    if (auto problem = writePictureFile(fileName, bytes)) {
        if (error != nullptr)
            *error = *problem;
        return false;
    }
    return true;
}

bool exportPicture(const RenderInput &input, const RenderStyle &style, const QString &fileName, const QSize &size,
                   QString *error)
{
    const SceneRenderer renderer(style);
    const QString title = input.scene ? galleryText(input.scene->title) : QString();
    return exportPainting(fileName, size, title,
                          [&](QPainter &painter, const QRectF &target) { renderer.paint(painter, target, input); }, error);
}

} // namespace fieldlab
