#include "widgets/scene_thumbnail.h"

#include "render/scene_renderer.h"

#include "fieldlab/scene.h"

#include <QPainter>

namespace fieldlab {

QPixmap sceneThumbnail(const Scene &scene, QSize size)
{
    const std::unique_ptr<System> field = buildSystem(scene.field);
    QPixmap pixmap(size);
    pixmap.fill(Qt::white);
    QPainter painter(&pixmap);
    RenderStyle style;
    style.scale = 0.45;
    style.legend = false;
    style.title = false;
    RenderInput input;
    input.scene = &scene;
    input.field = field.get();
    SceneRenderer(style).paint(painter, QRectF(QPointF(0, 0), QSizeF(size)), input);
    return pixmap;
}

} // namespace fieldlab
