"""Word classes the features are built from.

These lists say what a word *is* (a dry ingredient, a mixing verb, a group phrase);
what a sentence *does* is never read off them directly: each class only becomes a
feature whose weight the model learns from the corpus.
"""

from __future__ import annotations

from bakebot.language.text import stem


def _stems(words: str) -> frozenset[str]:
    return frozenset(stem(w) for w in words.split())


#: ingredient classes, by the stems of words in an ingredient's id or line
CATEGORIES: dict[str, frozenset[str]] = {
    "dry": _stems(
        "flour sugar salt soda powder cocoa cinnamon nutmeg ginger cloves allspice oats oatmeal cornmeal "
        "yeast spice spices starch cornstarch meal bran germ xanthan cardamom mace semolina polenta"
    ),
    "wet": _stems(
        "milk buttermilk egg eggs yolks yolk whites oil water vanilla extract juice honey molasses syrup "
        "yogurt cream coffee liqueur rum sauce vinegar applesauce puree mayonnaise wine brandy"
    ),
    "nut": _stems("nuts nut walnuts pecans almonds hazelnuts peanuts cashews pistachios macadamia"),
    "chocolate": _stems("chocolate chips chip morsels cocoa"),
    "fruit": _stems(
        "raisins cranberries berries blueberries raspberries strawberries cherries apples apple bananas "
        "banana dates fruit peaches blackberries lemon orange zest"
    ),
    "spice": _stems("cinnamon nutmeg ginger cloves allspice cardamom spice spices mace"),
    "extract": _stems("vanilla extract extracts flavoring"),
    "fat": _stems("butter margarine shortening oil lard"),
    "sweet": _stems("sugar honey syrup molasses"),
    "egg": _stems("egg eggs yolk yolks whites"),
    "leaven": _stems("soda powder yeast"),
    "veg": _stems("lettuce tomato tomatoes cucumber cucumbers onion onions pepper peppers carrot carrots celery"),
    "herb": _stems("parsley basil dill cilantro mint chives oregano thyme herbs"),
    "cheese": _stems("cheese parmesan feta cheddar mozzarella ricotta"),
}

#: group phrases of a sentence, by the stems they need, and the class they point to
CUES: dict[str, tuple[frozenset[str], str | None]] = {
    "dry": (_stems("dry"), "dry"),
    "wet": (_stems("wet"), "wet"),
    "liquid": (_stems("liquid liquids"), "wet"),
    "nuts": (_stems("nuts nut"), "nut"),
    "chips": (_stems("chips morsels"), "chocolate"),
    "fruit": (_stems("fruit berries"), "fruit"),
    "spices": (_stems("spices seasonings"), "spice"),
    "extracts": (_stems("extracts flavorings"), "extract"),
    "remaining": (_stems("remaining rest remainder"), None),
    "all": (_stems("all everything"), None),
    "other": (_stems("other"), None),
    "ingredients": (_stems("ingredients"), None),
    "except": (_stems("except but reserving"), None),
    "mixture": (_stems("mixture batter dough"), None),
}

#: words of the annotation's mixing rule (ANNOTATION.md rule 3), as one feature class
MIX_WORDS = _stems("mix stir beat cream whisk fold blend toss combine soften mash process pulse knead")

#: words of an ingredient line that say what it is for
LINE_WORDS = _stems(
    "optional divided topping garnish rolling dusting sprinkling serving greasing pan decoration "
    "frosting glaze icing filling crust reserved plus extra"
)

#: word classes of the annotation rules (ANNOTATION.md rules 7-12), each one feature class
WORD_CLASSES: dict[str, frozenset[str]] = {
    "uncovered": _stems(
        "chop chopped slice sliced crack melt melted microwave stove saucepan skillet heat boil simmer knead roll "
        "rolling cut cutter frost frosting ice icing glaze drizzle sprinkle garnish refrigerate refrigerator chill "
        "freeze freezer cover wrap flip invert remove rack toothpick test dice mince grate zest peel core drain "
        "toast pipe brush dip dust sift cube shred whip divide shape flatten unmold reserve reserved taste season "
        "adjust rotate rotating separate surface board floured halfway"
    ),
    "inert": _stems(
        "serve serving enjoy store storing airtight yields yield note tip leftovers stored servings repeat "
        "alternatively ideally"
    ),
    "wait": _stems("cool cooled cooling stand rest set sit sitting minutes completely"),
    "pan": _stems("pan sheet tray dish tin mold ramekin skillet plate platter cups liners parchment paper foil"),
    "greasing": _stems("grease greased spray sprayed line lined butter oil parchment"),
    "placing": _stems(
        "pour spread press drop spoon place transfer scoop shape form arrange layer portion fill put top"
    ),
    "oven": _stems("oven bake baked baking preheat preheated degrees"),
    "negation": _stems("not don't never avoid ungreased"),
}

#: first words of a sentence that tell rather than ask: advice, a tip, a description
OPENERS = _stems(
    "i we you it this these that they there he she my our some most the a an ideally alternatively tip note"
)

STOPWORDS = _stems("the a an of to and in into with for on at it them until or then is be your you")


def categories_of(stems: frozenset[str]) -> frozenset[str]:
    return frozenset(c for c, words in CATEGORIES.items() if stems & words)
