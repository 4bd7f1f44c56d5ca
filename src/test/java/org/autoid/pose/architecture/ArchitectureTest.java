package org.autoid.pose.architecture;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

/**
 * The folder tree is the architecture (README, "Layout"): a pure core, adapters around it, the
 * station and the apps on top; dependencies point inward only, and no packages form a cycle.
 * Main classes only: tests may reach anywhere.
 */
@AnalyzeClasses(packages = "org.autoid.pose", importOptions = ImportOption.DoNotIncludeTests.class)
class ArchitectureTest {
    /** The core computes: the JDK and commons-math, nothing else (no JavaFX, no IO libraries, no adapters). */
    @ArchTest
    static final ArchRule coreUsesOnlyTheJdkAndCommonsMath = classes().that().resideInAPackage("org.autoid.pose.core..")
            .should().onlyDependOnClassesThat().resideInAnyPackage("java..", "org.apache.commons.math3..", "org.autoid.pose.core..");

    @ArchTest
    static final ArchRule adaptersNeverReachUp = noClasses().that().resideInAPackage("org.autoid.pose.adapter..")
            .should().dependOnClassesThat().resideInAnyPackage("org.autoid.pose.station..", "org.autoid.pose.app..");

    /** Every package is its own slice: {@code app.cli} and {@code app.cli.batch} are two. */
    @ArchTest
    static final ArchRule noPackageCycles = slices().matching("org.autoid.pose.(**)").should().beFreeOfCycles();
}
