package org.autoid.pose.app.cli.batch;

import java.util.ArrayDeque;
import java.util.Iterator;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Consumer;
import java.util.function.Function;

/**
 * Runs a function over inputs on a fixed pool and hands the results on in input order. At most
 * {@code window} tasks are in flight, so memory stays bounded however many inputs there are.
 */
final class OrderedParallel {
    private OrderedParallel() {}

    static <I, O> void run(Iterator<I> inputs, int threads, int window, Function<I, O> work, Consumer<O> sink)
            throws InterruptedException {
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "batch-worker");
            t.setDaemon(true);
            return t;
        });
        try {
            ArrayDeque<Future<O>> inFlight = new ArrayDeque<>();
            while (inputs.hasNext() || !inFlight.isEmpty()) {
                while (inputs.hasNext() && inFlight.size() < window) {
                    I in = inputs.next();
                    inFlight.add(pool.submit(() -> work.apply(in)));
                }
                try {
                    sink.accept(inFlight.removeFirst().get());
                } catch (ExecutionException e) {
                    // work() turns every per-input failure into a result; anything else is a bug.
                    throw new IllegalStateException("batch worker failed", e.getCause());
                }
            }
        } finally {
            pool.shutdownNow();
        }
    }
}
