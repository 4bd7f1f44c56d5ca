package org.autoid.pose.adapter.ons;

import org.autoid.pose.core.autoid.NaptrRecord;

import java.util.List;
import java.util.concurrent.CompletableFuture;

/** Asks DNS for the NAPTR records of one name; fails with a {@link DnsFailure}. */
interface NaptrQuery {
    CompletableFuture<List<NaptrRecord>> query(String domain);
}
