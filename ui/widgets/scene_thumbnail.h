#pragma once
// The gallery's pictures: a scene drawn small by the renderer itself, without its runs (the field
// and the seeds are enough at that size, and cost nothing at start-up).

#include <QPixmap>
#include <QSize>

namespace fieldlab {

struct Scene;

/// The scene's field, seeds and view at size, on white, without legend or title. Throws the
/// field builder's error for a field that does not build.
QPixmap sceneThumbnail(const Scene &scene, QSize size = QSize(240, 150));

} // namespace fieldlab
