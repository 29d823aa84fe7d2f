"""BakeBot: read a recipe, infer its kitchen actions, plan and cook them with a robot."""

__version__ = "0.1.0"
