"""GLUT pop-up menus (glutCreateMenu ... glutAttachMenu) with submenus.

Headless, a menu is chosen with the launcher's --menu VALUE (the entry value of the
menu attached to the right button of the current window, searched through its
submenus); in a Tk window the attached button pops the menu up.
"""
__all__ = ['glutCreateMenu', 'glutDestroyMenu', 'glutGetMenu', 'glutSetMenu', 'glutAddMenuEntry', 'glutAddSubMenu', 'glutChangeToMenuEntry', 'glutChangeToSubMenu', 'glutRemoveMenuItem', 'glutAttachMenu', 'glutDetachMenu', 'glutMenuStatusFunc']

_menus = {}          # id -> Menu
_current = None
_next = 1


class Menu:
    def __init__(self, mid, func):
        self.id = mid
        self.func = func
        self.entries = []     # [label, value, submenu id or None]


def reset():
    global _current, _next
    _menus.clear()
    _current = None
    _next = 1


def _menu():
    if _current is None:
        from softgl.error import GLUTError
        raise GLUTError("no current menu")
    return _menus[_current]


def glutCreateMenu(func):
    global _current, _next
    m = Menu(_next, func)
    _menus[m.id] = m
    _current = m.id
    _next += 1
    return m.id


def glutDestroyMenu(menu):
    global _current
    _menus.pop(int(menu), None)
    if _current == int(menu):
        _current = None


def glutGetMenu():
    return _current or 0


def glutSetMenu(menu):
    global _current
    if int(menu) in _menus:
        _current = int(menu)


def glutAddMenuEntry(label, value):
    _menu().entries.append([label, int(value), None])


def glutAddSubMenu(label, submenu):
    _menu().entries.append([label, None, int(submenu)])


def glutChangeToMenuEntry(item, label, value):
    _menu().entries[int(item) - 1] = [label, int(value), None]


def glutChangeToSubMenu(item, label, submenu):
    _menu().entries[int(item) - 1] = [label, None, int(submenu)]


def glutRemoveMenuItem(item):
    del _menu().entries[int(item) - 1]


def glutAttachMenu(button):
    from softgl.GLUT import window
    window._need_window("glutAttachMenu").menus[int(button)] = _menu().id


def glutDetachMenu(button):
    from softgl.GLUT import window
    window._need_window("glutDetachMenu").menus.pop(int(button), None)


def glutMenuStatusFunc(func):
    """Accepted."""


glutMenuStateFunc = glutMenuStatusFunc
__all__.append("glutMenuStateFunc")


def num_items():
    return len(_menus[_current].entries) if _current in _menus else 0


def find(menu_id, value, seen=()):
    """(menu, value) of the entry with this value in the menu or its submenus."""
    m = _menus.get(menu_id)
    if m is None or menu_id in seen:
        return None
    for label, v, sub in m.entries:
        if sub is None and v == value:
            return m
        if sub is not None:
            r = find(sub, value, seen + (menu_id,))
            if r is not None:
                return r
    return None


def choose(value):
    """Choose the entry `value` of the menu attached to the current window."""
    global _current
    from softgl.GLUT import window
    w = window._current
    if w is None or not w.menus:
        return
    for button in sorted(w.menus, key=lambda b: b != 2):
        m = find(w.menus[button], value)
        if m is not None:
            _current = m.id
            m.func(value)
            return
