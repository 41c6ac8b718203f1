"""BOLeRo's ``bolero.utils``: configuration loading and input checks.

- :mod:`.module_loader`: ``from_dict``, ``from_yaml``, ``from_yaml_string``
  (BOLeRo's loader, built on :mod:`bolero_core.config`);
- :mod:`.validation`: ``check_random_state``, ``check_feedback``, ``check_context``;
- :mod:`.scaling`, :mod:`.ranking_svm`: aliases and a constructor adapter;
- :mod:`.testing`: ``all_subclasses`` and ``assert_pickle`` for conformance tests.
"""

from .._aliases import alias_modules
from .module_loader import from_dict, from_yaml, from_yaml_string
from .validation import check_random_state

alias_modules(__name__, {"scaling": "bolero_core.representation.scaling"})

__all__ = ["from_dict", "from_yaml", "from_yaml_string", "check_random_state"]
