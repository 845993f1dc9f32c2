#pragma once
// The scene: the gallery of lessons, the field as typed expressions (with the error under the
// offending line; the last valid field stays in use), a slider for every parameter, the field's
// Jacobian, and the view. A preset field can be switched to its typed formula; a typed field's
// title, description, variables (added, removed, renamed), parameters (with their sliders' ranges,
// saved in the scene) and time span are edited here too.

#include "fieldlab/scene.h"

#include <QWidget>

#include <utility>

class QFormLayout;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QPushButton;
class QTimer;
class QVBoxLayout;

namespace fieldlab {

class JacobianView;
class NumberEdit;
class ViewRangeEditor;

class ScenePanel : public QWidget {
    Q_OBJECT

public:
    /// A typed expression is applied once typing has paused this long (or at Enter), ms.
    static constexpr int kTypingPauseMs = 400;

    explicit ScenePanel(QWidget *parent = nullptr);

    /// The gallery entries: titles, resource paths and thumbnails.
    void setGallery(const QStringList &titles, const QStringList &paths, const QList<QPixmap> &thumbnails);
    /// Shows the scene's field and parameters for editing.
    void showScene(const Scene &scene);
    QListWidget *gallery() const { return m_gallery; }
    /// Highlights the gallery entry of `path` (a lesson opened by Page Down, a click or File ▸
    /// Open), or none when the scene is not a lesson of the gallery.
    void highlightLesson(const QString &path);
    /// The editor line of component i of a typed field (tests type into it).
    QLineEdit *componentEditor(int i) const;
    /// The name box of variable i of a typed field (Enter renames it).
    QLineEdit *variableNameEditor(int i) const;
    /// The error shown under the expressions ("" when the field is valid).
    QString fieldError() const;
    /// Says why an edit of the field was refused, under the expressions.
    void showFieldError(const QString &message);
    /// Applies the typed expressions now, as Enter does, instead of after the pause.
    void commitExpressions();
    /// Typed text not yet applied (the pause has not ended).
    bool hasPendingExpressions() const { return m_pending; }
    /// Shows the view (ranges, drawn components named by variables, log axes) without emitting.
    void showView(const ViewDef &view, const QStringList &variables);
    ViewRangeEditor *viewEditor() const { return m_view; }
    JacobianView *jacobianView() const { return m_jacobian; }

signals:
    void galleryActivated(const QString &path);
    /// A typed field that parsed, or a parameter's value: the new definition.
    void fieldEdited(const fieldlab::FieldDef &field);
    /// The view typed or chosen in the panel (already checked).
    void viewEdited(const fieldlab::ViewDef &view);
    /// "Type This Field": replace the preset by its formula as a typed field.
    void typeFieldRequested();
    void titleEdited(const QString &title);
    void descriptionEdited(const QString &description);
    void timeSpanEdited(double t0, double t1);
    void variableAddRequested();
    void variableRemoveRequested(int component);
    /// The name typed for variable component (Enter or leaving the box), not yet checked.
    void variableRenameRequested(int component, const QString &name);
    void parameterAddRequested(const QString &name, double value);
    void parameterRemoveRequested(const QString &name);
    /// A typed field's parameter's slider now runs from min to max (min < max); its value, if
    /// outside, is moved to the nearer end in the same edit.
    void parameterRangeEdited(const QString &name, double min, double max);

private:
    void rebuildParameters(const Scene &scene);
    /// The slider's range of a parameter: the typed field's saved one, or a span around value.
    std::pair<double, double> sliderRange(const std::string &name, double value) const;
    /// The parameter's row (value, slider, range) for name; typed: the field is typed.
    void addParameterRow(const std::string &name, double value, bool typed);
    /// The heading of variable i's line: d[name]/dt =, and its − when removable.
    QWidget *variableHeading(std::size_t i, const QString &variable, bool removable);
    void buildHeader(QVBoxLayout *layout);
    void showHeader(const Scene &scene);
    void showExpressions(const ExpressionDef &expression);

    QListWidget *m_gallery;
    QLabel *m_description;
    QWidget *m_header;
    QLineEdit *m_title;
    QPlainTextEdit *m_descriptionEdit;
    NumberEdit *m_t0, *m_t1;
    std::pair<double, double> m_span; ///< the scene's t0 and t1 as shown
    QWidget *m_expressionBox;
    QVBoxLayout *m_expressionLayout;
    std::vector<QLineEdit *> m_components;
    std::vector<QLineEdit *> m_variableNames;
    QLabel *m_error;
    QWidget *m_parameterBox;
    QFormLayout *m_parameterLayout;
    QWidget *m_newParameter;
    QLineEdit *m_newParameterName;
    JacobianView *m_jacobian;
    ViewRangeEditor *m_view;
    QTimer *m_typingPause;
    bool m_pending = false;
    FieldDef m_field; ///< the field as the panel shows it (a range chosen here is in it at once)
};

} // namespace fieldlab
