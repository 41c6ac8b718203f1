"""BOLeRo's ``bolero.controller``: :class:`bolero_core.controller.Controller` and its contextual twin."""

from bolero_core.controller import ContextualController, Controller

from .._aliases import alias_modules

alias_modules(__name__, {"controller": "bolero_core.controller"})

__all__ = ["Controller", "ContextualController"]
