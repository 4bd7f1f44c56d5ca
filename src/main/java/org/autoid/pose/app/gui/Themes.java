package org.autoid.pose.app.gui;

import javafx.scene.Scene;

/** The window's two themes: one shared style sheet plus a palette sheet each. */
public enum Themes {
    LIGHT("light.css"), DARK("dark.css");

    private final String sheet;

    Themes(String sheet) { this.sheet = sheet; }

    public static String url(String name) {
        var u = Themes.class.getResource(name);
        if (u == null) throw new IllegalStateException("missing style sheet " + name);
        return u.toExternalForm();
    }

    public void apply(Scene scene) {
        scene.getStylesheets().setAll(url("base.css"), url(sheet));
    }

    public static Themes of(Scene scene) {
        return scene.getStylesheets().stream().anyMatch(s -> s.endsWith("dark.css")) ? DARK : LIGHT;
    }
}
