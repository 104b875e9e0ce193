#pragma once
// Helpers for GUI tests that act as a person does: a click goes to the widget under the pointer,
// keys go to whatever has the focus, and text is typed key by key.
#include <QAbstractSpinBox>
#include <QApplication>
#include <QLineEdit>
#include <QStyle>
#include <QStyleOptionViewItem>
#include <QTreeWidget>
#include <QtTest>

namespace guidriver {

/// The deepest visible widget at `pos` (local to `w`), and `pos` mapped into it.
inline QWidget* widgetAt(QWidget* w, QPoint& pos) {
    QWidget* child = w->childAt(pos);
    if (!child)
        return w;
    pos = child->mapFrom(w, pos);
    return child;
}

/// A left click at `pos` of `w`, delivered to the widget under the pointer.
inline void click(QWidget* w, QPoint pos, Qt::KeyboardModifiers mods = {}) {
    QWidget* target = widgetAt(w, pos);
    QTest::mouseClick(target, Qt::LeftButton, mods, pos);
}

inline void click(QWidget* w) { click(w, w->rect().center()); }

/// A key press and release on the widget that has the keyboard focus (or `fallback`).
inline void key(Qt::Key k, Qt::KeyboardModifiers mods = {}, QWidget* fallback = nullptr) {
    QWidget* target = QApplication::focusWidget();
    if (!target)
        target = fallback;
    if (target)
        QTest::keyClick(target, k, mods);
}

/// Types `text` key by key into the focused widget.
inline void type(const QString& text, QWidget* fallback = nullptr) {
    QWidget* target = QApplication::focusWidget();
    if (!target)
        target = fallback;
    if (target)
        QTest::keyClicks(target, text);
}

/// Clicks into a spin box's text, selects all, types `text` and ends with `end` (Enter, Tab).
inline void typeInto(QAbstractSpinBox* spin, const QString& text, Qt::Key end = Qt::Key_Return) {
    auto* edit = spin->findChild<QLineEdit*>();
    click(edit ? static_cast<QWidget*>(edit) : spin);
    key(Qt::Key_A, Qt::ControlModifier, spin);
    type(text, spin);
    key(end, {}, spin);
}

/// Clicks into a line edit, selects all, types `text` and ends with `end`.
inline void typeInto(QLineEdit* edit, const QString& text, Qt::Key end = Qt::Key_Return) {
    click(edit);
    key(Qt::Key_A, Qt::ControlModifier, edit);
    type(text, edit);
    key(end, {}, edit);
}

/// Where an item's check box is drawn in the tree's viewport.
inline QRect checkBoxRect(QTreeWidget* tree, QTreeWidgetItem* item) {
    QStyleOptionViewItem opt;
    opt.initFrom(tree->viewport());
    opt.rect = tree->visualItemRect(item);
    opt.features = QStyleOptionViewItem::HasCheckIndicator | QStyleOptionViewItem::HasDisplay;
    opt.text = item->text(0);
    opt.font = tree->font();
    opt.fontMetrics = tree->fontMetrics();
    opt.decorationSize = tree->iconSize();
    opt.widget = tree;
    return tree->style()->subElementRect(QStyle::SE_ItemViewItemCheckIndicator, &opt, tree);
}

/// A click on a tree item's text, as a person selects it.
inline void clickItem(QTreeWidget* tree, QTreeWidgetItem* item) {
    tree->scrollToItem(item);
    const QRect r = tree->visualItemRect(item);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, QPoint(r.left() + r.width() / 2, r.center().y()));
}

/// The first item whose text contains `text`.
inline QTreeWidgetItem* findItem(QTreeWidget* tree, const QString& text) {
    const auto found = tree->findItems(text, Qt::MatchContains | Qt::MatchRecursive);
    return found.isEmpty() ? nullptr : found.front();
}

} // namespace guidriver
