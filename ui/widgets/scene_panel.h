#pragma once
// The scene: the gallery of lessons, the field as typed expressions (with the error under the
// offending line; the last valid field stays in use), a slider for every parameter, and the view.

#include "fieldlab/scene.h"

#include <QWidget>

class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QVBoxLayout;

namespace fieldlab {

class ViewRangeEditor;

class ScenePanel : public QWidget {
    Q_OBJECT

public:
    explicit ScenePanel(QWidget *parent = nullptr);

    /// The gallery entries: titles, resource paths and thumbnails.
    void setGallery(const QStringList &titles, const QStringList &paths, const QList<QPixmap> &thumbnails);
    /// Shows the scene's field and parameters for editing.
    void showScene(const Scene &scene);
    QListWidget *gallery() const { return m_gallery; }
    /// The editor line of component i of a typed field (tests type into it).
    QLineEdit *componentEditor(int i) const;
    /// The error shown under the expressions ("" when the field is valid).
    QString fieldError() const;
    /// Shows the view (ranges, drawn components named by variables, log axes) without emitting.
    void showView(const ViewDef &view, const QStringList &variables);
    ViewRangeEditor *viewEditor() const { return m_view; }

signals:
    void galleryActivated(const QString &path);
    /// A typed field that parsed: the new definition.
    void fieldEdited(const fieldlab::FieldDef &field);
    /// The view typed or chosen in the panel (already checked).
    void viewEdited(const fieldlab::ViewDef &view);

private:
    void rebuildParameters(const Scene &scene);
    void tryExpressions();

    QListWidget *m_gallery;
    QLabel *m_description;
    QWidget *m_expressionBox;
    QVBoxLayout *m_expressionLayout;
    std::vector<QLineEdit *> m_components;
    QLabel *m_error;
    QWidget *m_parameterBox;
    QFormLayout *m_parameterLayout;
    ViewRangeEditor *m_view;
    FieldDef m_field;
};

} // namespace fieldlab
